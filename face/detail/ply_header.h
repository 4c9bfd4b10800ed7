// A PLY file's header, checked before OpenMesh reads the file: OpenMesh's reader loops
// forever on some malformed headers (an element without a count, found by fuzzing) and
// allocates what the counts ask before reading the body. The header is (Turk's PLY
// format, as OpenMesh and Blender read it):
//
//   ply
//   format ascii|binary_little_endian|binary_big_endian 1.0
//   { comment ... | obj_info ... | element NAME COUNT | property TYPE NAME
//     | property list COUNT_TYPE TYPE NAME }
//   end_header
//
// with each property after an element. The counts must fit the body: an element takes at
// least its scalar properties' and list counts' bytes in binary (lists may be empty) and 2
// characters per property in ASCII ("0 "), so sum over elements of count * least <= body
// bytes.
#pragma once

#include <cstdint>
#include <string>

namespace phonoscope::face {

// The count of the header's "vertex" element (0 without one). Throws "path: PLY header:
// problem" unless the header is as above and its counts fit the file's size.
std::uintmax_t checkPlyHeader(const std::string& path);

}  // namespace phonoscope::face
