// What the fuzz targets share. Each target hands the bytes libFuzzer makes to one of the
// program's readers, which must either return what it read, sane (written back out and
// read again where the reader has a writer), or refuse it with std::runtime_error (the
// one-line message every reader throws). Any other exception, a crash, a sanitizer report,
// a hang or memory past libFuzzer's limit is a bug found.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace phonoscope::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A folder of this process (removed when it exits), for the files readers take.
const std::string& folder();

// The bytes in a file of that folder, for readers that take a path; `name` gives the
// extension the reader goes by.
std::string fileWith(const std::uint8_t* data, std::size_t size, const std::string& name);

// Aborts (a crash libFuzzer reports) unless `condition` holds.
inline void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace phonoscope::fuzz

// The entry point of a target: returns 0 after `body`, which reads `data` of `size` bytes
// and may throw std::runtime_error for refused input.
#define PHONOSCOPE_FUZZ_TARGET(body)                                                       \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {      \
    try {                                                                                  \
      body(data, size);                                                                    \
    } catch (const std::runtime_error&) {                                                  \
    }                                                                                      \
    return 0;                                                                              \
  }
