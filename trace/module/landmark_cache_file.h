// The landmark cache file: a shape predictor's arrays laid out flat, so that the predictor
// reads them in place from a read-only mapping of the file (trace/module/
// mapped_shape_predictor.h), followed by the face detector's serialised bytes. It lets the
// tracker load dlib's models in milliseconds instead of about a second.
//
// A cache records the dlib version and the size and modification time of the .dat it was
// made from; a cache that does not match is refused. So is one whose arrays do not fit
// together: every count, offset, split index and anchor is checked, so that predicting from
// an accepted cache never reads out of bounds, whatever its bytes.
//
// Layout (host order, little-endian; each array starts at a multiple of 64 bytes, the gaps
// are zero):
//   CacheHeader                        64 bytes
//   float      initial_shape[shape_size]
//   u32        level_first_tree[num_levels + 1]    level l has trees [first[l], first[l + 1])
//   u32        level_first_pixel[num_levels + 1]   level l has feature pixels likewise
//   u32        tree_first_split[num_trees + 1]     tree t has splits likewise, and its leaves
//                                                  start at leaf tree_first_split[t] + t
//   CacheSplit splits[num_splits]                  pixel indices within the tree's level
//   u32        anchors[num_pixels]                 a point of initial_shape per pixel
//   float      deltas[num_pixels][2]               the pixel's offset from that point
//   bytes      detector[detector_bytes]            dlib::serialize of the face detector
//   float      leaves[num_splits + num_trees][shape_size]
//
// The checksum covers every byte before the leaf values, about 1.6 MB of the 67 MB file.
// The leaf values are left out: checking them would read the whole file on every load
// (6-10 ms with its pages warm, 40-60 ms in a fresh process, against about 5 ms for the
// rest of the load), while no leaf value can make prediction read out of bounds, the
// writer syncs the file before renaming it into place so that a crash cannot leave a
// full-size file with missing data, and dlib's own .dat carries no checksum at all.
//
// A mapped cache must never be changed in place (a shorter file under a mapping faults
// its reader): the writer only ever replaces the file.
#pragma once

#include "trace/module/mapped_file.h"
#include "trace/module/shape_predictor_reader.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <string>

namespace phonoscope::trace::detail {

// Where a cache, and each array in it, starts.
inline constexpr std::size_t kCacheAlignment = 64;

struct CacheSplit {
  std::uint32_t idx1;
  std::uint32_t idx2;
  float thresh;
};

// The arrays of a validated cache, pointing into the bytes it was validated in.
struct LandmarkCacheView {
  std::size_t shape_size;
  std::size_t num_levels;
  const float* initial_shape;
  const std::uint32_t* level_first_tree;
  const std::uint32_t* level_first_pixel;
  const std::uint32_t* tree_first_split;
  const CacheSplit* splits;
  const std::uint32_t* anchors;
  const float* deltas;
  const float* leaves;
  const char* detector;
  std::size_t detector_size;
};

// Zero-filled heap bytes starting at a kCacheAlignment boundary, as a mapped file does.
class CacheBytes {
 public:
  explicit CacheBytes(std::size_t size);
  unsigned char* data() { return data_.get(); }
  const unsigned char* data() const { return data_.get(); }
  std::size_t size() const { return size_; }

 private:
  struct AlignedDelete {
    void operator()(unsigned char* bytes) const { ::operator delete(bytes, std::align_val_t{kCacheAlignment}); }
  };
  std::unique_ptr<unsigned char, AlignedDelete> data_;
  std::size_t size_;
};

// `predictor` and `detector_bytes` laid out as a cache made from the file stamped `source`.
// Throws "name: problem" when the layout cannot express the predictor (a tree without
// splits + 1 leaves of the shape's size, per-level counts that differ, counts beyond 32
// bits). Index ranges are left to viewLandmarkCache.
CacheBytes encodeLandmarkCache(const ShapePredictorData& predictor, const std::string& detector_bytes,
                               const FileStamp& source, const std::string& name);

// Writes `bytes` to a temporary file beside `path` (".NAME.tmpPID.XXXXXX", mode 0600),
// syncs it and renames it over `path`, so that readers never see a partial file. Removes
// first the temporaries of writers that were killed. Throws "path: problem" when it cannot,
// leaving no temporary behind.
void writeLandmarkCache(const std::string& path, const CacheBytes& bytes);

// Checks that the `size` bytes at `bytes`, which must start at a kCacheAlignment boundary,
// are a whole, undamaged cache made from the file stamped `source` with this dlib version,
// and returns views of its arrays. Throws "name: problem" otherwise. Reads only the bytes
// before the leaf values.
LandmarkCacheView viewLandmarkCache(const unsigned char* bytes, std::size_t size, const FileStamp& source,
                                    const std::string& name);

}  // namespace phonoscope::trace::detail
