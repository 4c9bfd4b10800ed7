// A PLY file checked whole before OpenMesh reads it: OpenMesh's reader loops forever or
// allocates without bound on some malformed files (an element without a count, a list of
// negative length: found by fuzzing), and allocates what the counts ask before reading the
// body. The file is (Turk's PLY format, as OpenMesh and Blender read it):
//
//   ply
//   format ascii|binary_little_endian|binary_big_endian 1.0
//   { comment ... | obj_info ... | element NAME COUNT | property TYPE NAME
//     | property list COUNT_TYPE TYPE NAME }
//   end_header
//   BODY: each element's COUNT items in order, each item its properties' values in order, a
//   list its length then that many values (whitespace-separated numbers in ASCII, the types'
//   bytes in binary)
//
// with each property after an element. Checked: the header as above; every value in the body
// there and a number of its type (a whole number within the type's range for integer types);
// list lengths 0..kMaxPlyListLength; the face element's vertex indices (vertex_indices or
// vertex_index) within the vertex count. The counts are checked against the file's size
// before the body is walked: an item takes at least its scalar properties' and list lengths'
// bytes in binary (lists may be empty) and 2 characters per property in ASCII ("0 ").
#pragma once

#include <cstdint>
#include <string>

namespace phonoscope::face {

inline constexpr std::uintmax_t kMaxPlyListLength = 65536;  // corners of one face

// The file's bytes, read once, checked (the reader then parses these bytes, not the file
// again, so what it reads is what was checked). Throws "path: PLY: problem" unless the
// file is as above.
std::string readCheckedPly(const std::string& path);

// The count of the "vertex" element as the header declares it (0 without one), the header
// alone read and checked: for limits checked before the file is read. Throws as readCheckedPly.
std::uintmax_t plyVertexCount(const std::string& path);

}  // namespace phonoscope::face
