#include "trace/module/mapped_shape_predictor.h"

#include <utility>

namespace phonoscope::trace::detail {
namespace {

dlib::matrix<float, 0, 1> initialShapeOf(const LandmarkCacheView& cache) {
  dlib::matrix<float, 0, 1> shape(static_cast<long>(cache.shape_size));
  for (long i = 0; i < shape.size(); ++i) shape(i) = cache.initial_shape[i];
  return shape;
}

std::vector<std::vector<unsigned long>> anchorsOf(const LandmarkCacheView& cache) {
  std::vector<std::vector<unsigned long>> anchors(cache.num_levels);
  for (std::size_t level = 0; level < cache.num_levels; ++level)
    anchors[level].assign(cache.anchors + cache.level_first_pixel[level],
                          cache.anchors + cache.level_first_pixel[level + 1]);
  return anchors;
}

std::vector<std::vector<dlib::vector<float, 2>>> deltasOf(const LandmarkCacheView& cache) {
  std::vector<std::vector<dlib::vector<float, 2>>> deltas(cache.num_levels);
  for (std::size_t level = 0; level < cache.num_levels; ++level) {
    deltas[level].reserve(cache.level_first_pixel[level + 1] - cache.level_first_pixel[level]);
    for (std::uint32_t i = cache.level_first_pixel[level]; i < cache.level_first_pixel[level + 1]; ++i)
      deltas[level].emplace_back(cache.deltas[2 * i], cache.deltas[2 * i + 1]);
  }
  return deltas;
}

}  // namespace

MappedShapePredictor::MappedShapePredictor(std::shared_ptr<const void> storage, const LandmarkCacheView& cache)
    : storage_(std::move(storage)),
      shape_size_(cache.shape_size),
      level_first_tree_(cache.level_first_tree),
      tree_first_split_(cache.tree_first_split),
      splits_(cache.splits),
      leaves_(cache.leaves),
      initial_shape_(initialShapeOf(cache)),
      anchor_idx_(anchorsOf(cache)),
      deltas_(deltasOf(cache)) {}

void MappedShapePredictor::addForestOutputs(std::size_t level, const std::vector<float>& feature_pixel_values,
                                            dlib::matrix<float, 0, 1>& current_shape) const {
  float* const shape = &current_shape(0);
  for (std::uint32_t tree = level_first_tree_[level]; tree < level_first_tree_[level + 1]; ++tree) {
    // Element by element, as dlib's matrix += matrix, so the sums are the same floats.
    const float* const leaf = selectedLeaf(tree, feature_pixel_values);
    for (std::size_t i = 0; i < shape_size_; ++i) shape[i] += leaf[i];
  }
}

// dlib::impl::regression_tree::operator(): the children of node i are 2i + 1 (the
// difference exceeds the threshold) and 2i + 2; the node reached past the splits is a leaf.
const float* MappedShapePredictor::selectedLeaf(std::uint32_t tree,
                                                const std::vector<float>& feature_pixel_values) const {
  const std::uint32_t first_split = tree_first_split_[tree];
  const std::uint32_t num_splits = tree_first_split_[tree + 1] - first_split;
  const CacheSplit* const splits = splits_ + first_split;
  std::uint32_t i = 0;
  while (i < num_splits) {
    const CacheSplit& split = splits[i];
    const float difference = feature_pixel_values[split.idx1] - feature_pixel_values[split.idx2];
    i = difference > split.thresh ? 2 * i + 1 : 2 * i + 2;
  }
  // Tree t's leaves follow those of the trees before it, which have first_split + t leaves.
  const std::size_t leaf = std::size_t{first_split} + tree + (i - num_splits);
  return leaves_ + leaf * shape_size_;
}

// The end of dlib::shape_predictor::operator(): from the unit face box to image pixels.
dlib::full_object_detection MappedShapePredictor::toDetection(const dlib::matrix<float, 0, 1>& shape,
                                                              const dlib::rectangle& box) {
  const dlib::point_transform_affine tform_to_img = dlib::impl::unnormalizing_tform(box);
  std::vector<dlib::point> parts(std::size_t(shape.size() / 2));
  for (unsigned long i = 0; i < parts.size(); ++i) parts[i] = tform_to_img(dlib::impl::location(shape, i));
  return dlib::full_object_detection(box, parts);
}

}  // namespace phonoscope::trace::detail
