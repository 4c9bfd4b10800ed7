// dlib's shape predictor (the 68-point face landmark model) predicting straight from a
// landmark cache's arrays (trace/module/landmark_cache_file.h), normally a read-only
// mapping of the cache file, instead of from a dlib::shape_predictor's 120,000 separately
// allocated leaf vectors. Making one costs only the small per-level tables dlib's
// functions take; the 65 MB of leaf values are never copied, and their pages fault in from
// the page cache as predictions first touch them.
//
// Predictions are bit-identical to dlib::shape_predictor's: operator() is
// dlib::shape_predictor::operator() (dlib/image_processing/shape_predictor.h) step by step,
// with dlib's own feature extraction and transforms; only the walk down each regression
// tree and the addition of its leaf to the shape read the cache's arrays.
#pragma once

#include "trace/module/landmark_cache_file.h"

#include <dlib/image_processing/full_object_detection.h>
#include <dlib/image_processing/shape_predictor.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace phonoscope::trace::detail {

class MappedShapePredictor {
 public:
  // Predicts from `cache`, a view (viewLandmarkCache) of bytes that `storage` keeps alive
  // (a MappedFile or CacheBytes); copies share them. Safe to use from several threads.
  MappedShapePredictor(std::shared_ptr<const void> storage, const LandmarkCacheView& cache);

  unsigned long num_parts() const { return static_cast<unsigned long>(shape_size_ / 2); }

  // The shape in `box` of `image`, any image type dlib's generic image interface takes.
  template <class Image>
  dlib::full_object_detection operator()(const Image& image, const dlib::rectangle& box) const {
    dlib::matrix<float, 0, 1> current_shape = initial_shape_;
    std::vector<float> feature_pixel_values;
    for (std::size_t level = 0; level < anchor_idx_.size(); ++level) {
      dlib::impl::extract_feature_pixel_values(image, box, current_shape, initial_shape_, anchor_idx_[level],
                                               deltas_[level], feature_pixel_values);
      addForestOutputs(level, feature_pixel_values, current_shape);
    }
    return toDetection(current_shape, box);
  }

 private:
  // current_shape += the leaf each tree of `level` selects, as dlib's loop over the forest.
  void addForestOutputs(std::size_t level, const std::vector<float>& feature_pixel_values,
                        dlib::matrix<float, 0, 1>& current_shape) const;
  const float* selectedLeaf(std::uint32_t tree, const std::vector<float>& feature_pixel_values) const;
  static dlib::full_object_detection toDetection(const dlib::matrix<float, 0, 1>& shape,
                                                 const dlib::rectangle& box);

  std::shared_ptr<const void> storage_;
  std::size_t shape_size_;
  const std::uint32_t* level_first_tree_;
  const std::uint32_t* tree_first_split_;
  const CacheSplit* splits_;
  const float* leaves_;
  // What dlib's functions take, built from the cache.
  dlib::matrix<float, 0, 1> initial_shape_;
  std::vector<std::vector<unsigned long>> anchor_idx_;
  std::vector<std::vector<dlib::vector<float, 2>>> deltas_;
};

}  // namespace phonoscope::trace::detail
