#include "trace/module/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace phonoscope::trace::detail {
namespace {

[[noreturn]] void failWithErrno(const std::string& path, const char* what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

FileStamp stampOf(const struct stat& st) {
  return {std::uint64_t(st.st_size), std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

// Closes the descriptor on every way out of the constructor; the mapping outlives it.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

FileStamp statFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) failWithErrno(path, "cannot stat");
  return stampOf(st);
}

MappedFile::MappedFile(const std::string& path, Prefault prefault) {
  // O_NONBLOCK: a FIFO in the file's place fails below instead of blocking the open.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) failWithErrno(path, "cannot open");
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) failWithErrno(path, "cannot stat");
  if (!S_ISREG(st.st_mode)) throw std::runtime_error(path + ": not a regular file");
  if (st.st_size == 0) throw std::runtime_error(path + ": empty file");
  // MAP_POPULATE faults every page in with one call rather than one by one.
  const int flags = MAP_PRIVATE | (prefault == Prefault::kAll ? MAP_POPULATE : 0);
  void* mapped = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, flags, file.fd, 0);
  if (mapped == MAP_FAILED) failWithErrno(path, "cannot map");
  data_ = static_cast<const unsigned char*>(mapped);
  size_ = std::size_t(st.st_size);
  stamp_ = stampOf(st);
}

MappedFile::~MappedFile() { ::munmap(const_cast<unsigned char*>(data_), size_); }

}  // namespace phonoscope::trace::detail
