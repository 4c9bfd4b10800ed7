// A whole file mapped read-only into memory, so that the landmark model's reader and
// predictor work on its bytes in place, and the size and modification time that tell
// whether a file has changed since a cache was made from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace phonoscope::trace::detail {

struct FileStamp {
  std::uint64_t size = 0;
  std::int64_t mtime_ns = 0;
};

// Throws "path: problem" when `path` cannot be stat'ed.
FileStamp statFile(const std::string& path);

// Whether a mapping faults every page in at once (a file read from end to end) or each
// page on first touch (a file read sparsely).
enum class Prefault { kAll, kOnTouch };

class MappedFile {
 public:
  // Maps the regular, non-empty file `path`. Throws "path: problem" when it cannot.
  MappedFile(const std::string& path, Prefault prefault);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }
  // The stamp of the file that was mapped, taken from the same open descriptor.
  const FileStamp& stamp() const { return stamp_; }

 private:
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
  FileStamp stamp_;
};

}  // namespace phonoscope::trace::detail
