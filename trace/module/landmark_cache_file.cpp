#include "trace/module/landmark_cache_file.h"

#include <dlib/revision.h>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace phonoscope::trace::detail {
namespace {

namespace fs = std::filesystem;

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the cache stores host-order values");
static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4);
static_assert(sizeof(CacheSplit) == 12 && offsetof(CacheSplit, idx2) == 4 && offsetof(CacheSplit, thresh) == 8 &&
              std::is_trivially_copyable_v<CacheSplit>);

constexpr char kMagic[8] = {'P', 'S', 'L', 'M', 'C', 'A', 'C', 'H'};
constexpr std::uint32_t kFormatVersion = 2;
constexpr std::uint32_t kDlibVersion = DLIB_MAJOR_VERSION * 10000 + DLIB_MINOR_VERSION * 100 + DLIB_PATCH_VERSION;

struct CacheHeader {
  char magic[8];
  std::uint64_t checksum;  // of the bytes from the next field up to the leaf values
  std::uint32_t format_version;
  std::uint32_t dlib_version;
  std::uint64_t source_size;
  std::int64_t source_mtime_ns;
  std::uint32_t shape_size;
  std::uint32_t num_levels;
  std::uint32_t num_trees;
  std::uint32_t num_splits;
  std::uint32_t num_pixels;
  std::uint32_t detector_bytes;
};
static_assert(sizeof(CacheHeader) == 64 && std::is_trivially_copyable_v<CacheHeader>);
constexpr std::size_t kChecksummedFrom = offsetof(CacheHeader, checksum) + sizeof(std::uint64_t);

// Byte offsets of a cache's arrays, and its size (0 when its counts overflow).
struct CacheLayout {
  std::uint64_t initial_shape, level_first_tree, level_first_pixel, tree_first_split, splits, anchors, deltas,
      detector, leaves, size;
};

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw std::runtime_error(name + ": " + problem);
}

std::uint64_t rotateLeft(std::uint64_t x, int bits) { return (x << bits) | (x >> (64 - bits)); }

// Detects accidental damage, not tampering. Four independent lanes of xxHash64's round keep
// it at memory speed; every step is a bijection, so any single changed word changes the sum.
std::uint64_t checksum(const unsigned char* bytes, std::size_t size) {
  constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87u;
  constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Fu;
  std::uint64_t lanes[4] = {kPrime1, kPrime2, 0, ~kPrime1};
  std::size_t i = 0;
  for (; i + sizeof lanes <= size; i += sizeof lanes) {
    for (int lane = 0; lane < 4; ++lane) {
      std::uint64_t word;
      std::memcpy(&word, bytes + i + lane * sizeof word, sizeof word);
      lanes[lane] = rotateLeft(lanes[lane] + word * kPrime2, 31) * kPrime1;
    }
  }
  std::uint64_t sum = size;
  for (std::uint64_t lane : lanes) sum = rotateLeft(sum ^ lane, 27) * kPrime1;
  for (; i < size; ++i) sum = rotateLeft(sum ^ bytes[i], 11) * kPrime1;
  return sum;
}

// Places arrays one after another at kCacheAlignment boundaries, noting any overflow.
class LayoutBuilder {
 public:
  std::uint64_t place(std::uint64_t count, std::uint64_t element_size) {
    std::uint64_t offset, bytes;
    overflow_ = overflow_ || __builtin_add_overflow(end_, kCacheAlignment - 1, &offset);
    offset &= ~std::uint64_t{kCacheAlignment - 1};
    overflow_ = overflow_ || __builtin_mul_overflow(count, element_size, &bytes) ||
                __builtin_add_overflow(offset, bytes, &end_);
    return offset;
  }
  std::uint64_t size() const { return overflow_ ? 0 : end_; }

 private:
  std::uint64_t end_ = sizeof(CacheHeader);
  bool overflow_ = false;
};

CacheLayout layoutFor(const CacheHeader& header) {
  const std::uint64_t num_leaves = std::uint64_t{header.num_splits} + header.num_trees;
  LayoutBuilder builder;
  CacheLayout layout;
  layout.initial_shape = builder.place(header.shape_size, sizeof(float));
  layout.level_first_tree = builder.place(header.num_levels + std::uint64_t{1}, 4);
  layout.level_first_pixel = builder.place(header.num_levels + std::uint64_t{1}, 4);
  layout.tree_first_split = builder.place(header.num_trees + std::uint64_t{1}, 4);
  layout.splits = builder.place(header.num_splits, sizeof(CacheSplit));
  layout.anchors = builder.place(header.num_pixels, 4);
  layout.deltas = builder.place(header.num_pixels, 2 * sizeof(float));
  layout.detector = builder.place(header.detector_bytes, 1);
  layout.leaves = builder.place(num_leaves, header.shape_size * sizeof(float));
  layout.size = builder.size();
  return layout;
}

// ---- Writing ----

std::uint32_t checkedU32(std::uint64_t value, const std::string& name) {
  if (value > std::numeric_limits<std::uint32_t>::max()) fail(name, "count too large");
  return std::uint32_t(value);
}

void checkTreeFitsLayout(const dlib::impl::regression_tree& tree, long shape_size, const std::string& name) {
  if (tree.leaf_values.size() != tree.splits.size() + 1)
    fail(name, "regression tree does not have one leaf more than splits");
  for (const auto& leaf : tree.leaf_values)
    if (leaf.size() != shape_size) fail(name, "leaf size differs from the shape size");
}

// The header's counts: trees, splits and feature pixels over all levels.
void countInto(CacheHeader& header, const ShapePredictorData& data, const std::string& name) {
  const std::size_t num_levels = data.forests.size();
  if (data.anchor_idx.size() != num_levels || data.deltas.size() != num_levels)
    fail(name, "cascade level counts differ");
  if (data.initial_shape.size() == 0) fail(name, "empty shape");
  std::uint64_t num_trees = 0, num_splits = 0, num_pixels = 0;
  for (std::size_t level = 0; level < num_levels; ++level) {
    if (data.anchor_idx[level].size() != data.deltas[level].size()) fail(name, "anchor/delta counts differ");
    num_pixels += data.deltas[level].size();
    num_trees += data.forests[level].size();
    for (const auto& tree : data.forests[level]) {
      checkTreeFitsLayout(tree, data.initial_shape.size(), name);
      num_splits += tree.splits.size();
    }
  }
  header.shape_size = checkedU32(std::uint64_t(data.initial_shape.size()), name);
  header.num_levels = checkedU32(num_levels, name);
  header.num_trees = checkedU32(num_trees, name);
  header.num_splits = checkedU32(num_splits, name);
  header.num_pixels = checkedU32(num_pixels, name);
}

CacheHeader headerFor(const ShapePredictorData& data, std::size_t detector_bytes, const FileStamp& source,
                      const std::string& name) {
  CacheHeader header{};
  std::memcpy(header.magic, kMagic, sizeof kMagic);
  header.format_version = kFormatVersion;
  header.dlib_version = kDlibVersion;
  header.source_size = source.size;
  header.source_mtime_ns = source.mtime_ns;
  countInto(header, data, name);
  header.detector_bytes = checkedU32(detector_bytes, name);
  return header;
}

// Copies values to consecutive bytes of a cache, from the start of one of its arrays.
class ArrayWriter {
 public:
  ArrayWriter(CacheBytes& bytes, std::uint64_t offset, const std::string& name)
      : next_(bytes.data() + offset), name_(name) {}
  void putU32(std::uint64_t value) {
    const std::uint32_t narrowed = checkedU32(value, name_);
    putBytes(&narrowed, sizeof narrowed);
  }
  void putFloats(const float* values, std::size_t count) { putBytes(values, count * sizeof(float)); }
  void putBytes(const void* data, std::size_t size) {
    std::memcpy(next_, data, size);
    next_ += size;
  }

 private:
  unsigned char* next_;
  const std::string& name_;
};

void putTables(CacheBytes& bytes, const CacheLayout& layout, const ShapePredictorData& data,
               const std::string& name) {
  ArrayWriter level_first_tree(bytes, layout.level_first_tree, name);
  ArrayWriter level_first_pixel(bytes, layout.level_first_pixel, name);
  ArrayWriter tree_first_split(bytes, layout.tree_first_split, name);
  std::uint64_t trees = 0, pixels = 0, splits = 0;
  for (std::size_t level = 0; level < data.forests.size(); ++level) {
    level_first_tree.putU32(trees);
    level_first_pixel.putU32(pixels);
    trees += data.forests[level].size();
    pixels += data.deltas[level].size();
    for (const auto& tree : data.forests[level]) {
      tree_first_split.putU32(splits);
      splits += tree.splits.size();
    }
  }
  level_first_tree.putU32(trees);
  level_first_pixel.putU32(pixels);
  tree_first_split.putU32(splits);
}

void putSplits(CacheBytes& bytes, const CacheLayout& layout, const ShapePredictorData& data,
               const std::string& name) {
  ArrayWriter out(bytes, layout.splits, name);
  for (const auto& forest : data.forests)
    for (const auto& tree : forest)
      for (const auto& split : tree.splits) {
        out.putU32(split.idx1);
        out.putU32(split.idx2);
        out.putFloats(&split.thresh, 1);
      }
}

void putPixels(CacheBytes& bytes, const CacheLayout& layout, const ShapePredictorData& data,
               const std::string& name) {
  ArrayWriter anchors(bytes, layout.anchors, name);
  ArrayWriter deltas(bytes, layout.deltas, name);
  for (std::size_t level = 0; level < data.deltas.size(); ++level) {
    for (unsigned long anchor : data.anchor_idx[level]) anchors.putU32(anchor);
    for (const auto& delta : data.deltas[level]) {
      deltas.putFloats(&delta.x(), 1);
      deltas.putFloats(&delta.y(), 1);
    }
  }
}

void putLeaves(CacheBytes& bytes, const CacheLayout& layout, const ShapePredictorData& data,
               const std::string& name) {
  ArrayWriter out(bytes, layout.leaves, name);
  for (const auto& forest : data.forests)
    for (const auto& tree : forest)
      for (const auto& leaf : tree.leaf_values) out.putFloats(&leaf(0), leaf.size());
}

// False, with errno set, when the bytes could not all be written.
bool writeAll(int fd, const unsigned char* bytes, std::size_t size) {
  for (std::size_t written = 0; written < size;) {
    const ssize_t n = ::write(fd, bytes + written, size - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    written += std::size_t(n);
  }
  return true;
}

// A temporary of the cache `path` is ".NAME.tmpPID.XXXXXX" beside it.
std::string temporaryPrefix(const fs::path& path) { return "." + path.filename().string() + ".tmp"; }

// Removes the temporaries of `path` whose writer has gone (killed while writing).
void removeStaleTemporaries(const fs::path& path) {
  const std::string prefix = temporaryPrefix(path);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::atol(name.c_str() + prefix.size());
    std::error_code ignored;
    if (pid > 0 && pid != ::getpid() && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove(it->path(), ignored);
  }
}

// ---- Reading ----

CacheHeader checkedHeader(const unsigned char* bytes, std::size_t size, const FileStamp& source,
                          const std::string& name) {
  CacheHeader header;
  if (size < sizeof header) fail(name, "truncated");
  if (reinterpret_cast<std::uintptr_t>(bytes) % kCacheAlignment != 0) fail(name, "cache bytes are not aligned");
  std::memcpy(&header, bytes, sizeof header);
  if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0) fail(name, "not a landmark cache");
  if (header.format_version != kFormatVersion) fail(name, "other cache format version");
  if (header.dlib_version != kDlibVersion) fail(name, "made with another dlib version");
  if (header.source_size != source.size || header.source_mtime_ns != source.mtime_ns)
    fail(name, "made from another version of the model file");
  return header;
}

template <class T>
const T* arrayAt(const unsigned char* bytes, std::uint64_t offset) {
  return reinterpret_cast<const T*>(bytes + offset);
}

LandmarkCacheView viewOf(const unsigned char* bytes, const CacheHeader& header, const CacheLayout& layout) {
  return {header.shape_size,
          header.num_levels,
          arrayAt<float>(bytes, layout.initial_shape),
          arrayAt<std::uint32_t>(bytes, layout.level_first_tree),
          arrayAt<std::uint32_t>(bytes, layout.level_first_pixel),
          arrayAt<std::uint32_t>(bytes, layout.tree_first_split),
          arrayAt<CacheSplit>(bytes, layout.splits),
          arrayAt<std::uint32_t>(bytes, layout.anchors),
          arrayAt<float>(bytes, layout.deltas),
          arrayAt<float>(bytes, layout.leaves),
          arrayAt<char>(bytes, layout.detector),
          header.detector_bytes};
}

// first[0..count] must rise from 0 to `total`, so that each range [first[i], first[i + 1])
// lies within [0, total).
void checkBoundaries(const std::uint32_t* first, std::size_t count, std::uint32_t total, const std::string& what,
                     const std::string& name) {
  if (first[0] != 0 || first[count] != total) fail(name, what + " do not add up");
  for (std::size_t i = 0; i < count; ++i)
    if (first[i + 1] < first[i]) fail(name, what + " overlap");
}

void checkTree(const LandmarkCacheView& view, std::uint32_t tree, std::uint32_t num_pixels,
               const std::string& name) {
  const std::uint32_t first = view.tree_first_split[tree], last = view.tree_first_split[tree + 1];
  const std::uint64_t num_leaves = last - first + std::uint64_t{1};
  if ((num_leaves & (num_leaves - 1)) != 0) fail(name, "regression tree is not complete");
  for (std::uint32_t i = first; i < last; ++i)
    if (view.splits[i].idx1 >= num_pixels || view.splits[i].idx2 >= num_pixels)
      fail(name, "split refers to a feature pixel that does not exist");
}

void checkStructure(const LandmarkCacheView& view, const CacheHeader& header, const std::string& name) {
  if (view.shape_size % 2 != 0 || view.shape_size == 0) fail(name, "shape size is zero or odd");
  checkBoundaries(view.level_first_tree, view.num_levels, header.num_trees, "level trees", name);
  checkBoundaries(view.level_first_pixel, view.num_levels, header.num_pixels, "level pixels", name);
  checkBoundaries(view.tree_first_split, header.num_trees, header.num_splits, "tree splits", name);
  for (std::size_t level = 0; level < view.num_levels; ++level) {
    const std::uint32_t num_pixels = view.level_first_pixel[level + 1] - view.level_first_pixel[level];
    for (std::uint32_t tree = view.level_first_tree[level]; tree < view.level_first_tree[level + 1]; ++tree)
      checkTree(view, tree, num_pixels, name);
  }
  for (std::uint32_t i = 0; i < header.num_pixels; ++i)
    if (view.anchors[i] >= view.shape_size / 2) fail(name, "anchor is not a point of the shape");
}

}  // namespace

CacheBytes::CacheBytes(std::size_t size)
    : data_(static_cast<unsigned char*>(::operator new(size, std::align_val_t{kCacheAlignment}))), size_(size) {
  std::memset(data_.get(), 0, size);
}

CacheBytes encodeLandmarkCache(const ShapePredictorData& predictor, const std::string& detector_bytes,
                               const FileStamp& source, const std::string& name) {
  CacheHeader header = headerFor(predictor, detector_bytes.size(), source, name);
  const CacheLayout layout = layoutFor(header);
  if (layout.size == 0) fail(name, "cache too large");
  CacheBytes bytes(layout.size);
  ArrayWriter(bytes, layout.initial_shape, name).putFloats(&predictor.initial_shape(0), header.shape_size);
  putTables(bytes, layout, predictor, name);
  putSplits(bytes, layout, predictor, name);
  putPixels(bytes, layout, predictor, name);
  ArrayWriter(bytes, layout.detector, name).putBytes(detector_bytes.data(), detector_bytes.size());
  putLeaves(bytes, layout, predictor, name);
  std::memcpy(bytes.data(), &header, sizeof header);
  header.checksum = checksum(bytes.data() + kChecksummedFrom, layout.leaves - kChecksummedFrom);
  std::memcpy(bytes.data(), &header, kChecksummedFrom);
  return bytes;
}

void writeLandmarkCache(const std::string& path, const CacheBytes& bytes) {
  removeStaleTemporaries(path);
  const fs::path target(path);
  std::string temporary =
      (target.parent_path() / (temporaryPrefix(target) + std::to_string(::getpid()) + ".XXXXXX")).string();
  const int fd = ::mkostemp(temporary.data(), O_CLOEXEC);
  if (fd < 0) fail(path, std::string("cannot create a temporary file: ") + std::strerror(errno));
  // Synced before the rename, so that after a crash `path` is the old file or all of the new.
  bool ok = writeAll(fd, bytes.data(), bytes.size()) && ::fsync(fd) == 0;
  ok = ::close(fd) == 0 && ok;
  ok = ok && ::rename(temporary.c_str(), path.c_str()) == 0;
  if (!ok) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    fail(path, "cannot write: " + reason);
  }
}

LandmarkCacheView viewLandmarkCache(const unsigned char* bytes, std::size_t size, const FileStamp& source,
                                    const std::string& name) {
  const CacheHeader header = checkedHeader(bytes, size, source, name);
  const CacheLayout layout = layoutFor(header);
  if (layout.size != size) fail(name, "size does not match its counts");
  if (checksum(bytes + kChecksummedFrom, layout.leaves - kChecksummedFrom) != header.checksum)
    fail(name, "checksum mismatch");
  const LandmarkCacheView view = viewOf(bytes, header, layout);
  checkStructure(view, header, name);
  return view;
}

}  // namespace phonoscope::trace::detail
