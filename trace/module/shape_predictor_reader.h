// dlib's shape predictor file (shape_predictor_68_face_landmarks.dat) read fast: decoded
// exactly as dlib::deserialize decodes it, bit for bit, but from the bytes in memory rather
// than one std::istream call per number, several times faster on the 100 MB model. What it
// yields is the predictor's contents as plain data, which the landmark cache is made from
// (trace/module/landmark_cache_file.h).
#pragma once

#include <dlib/image_processing/shape_predictor.h>

#include <cstddef>
#include <string>
#include <vector>

namespace phonoscope::trace::detail {

// What a dlib::shape_predictor's serialised form holds.
struct ShapePredictorData {
  dlib::matrix<float, 0, 1> initial_shape;  // the mean shape, (x0, y0, x1, y1, ...) in the unit face box
  std::vector<std::vector<dlib::impl::regression_tree>> forests;  // one forest per cascade level
  // Per cascade level, each feature pixel as a point of initial_shape plus an offset.
  std::vector<std::vector<unsigned long>> anchor_idx;
  std::vector<std::vector<dlib::vector<float, 2>>> deltas;
};

// Throws "name: problem" unless the shape has an even, non-zero size, every leaf has that
// size, every tree is complete with splits + 1 leaves, every split compares pixels of its
// own cascade level and every anchor is a point of the shape: what prediction needs so as
// never to read out of bounds.
void validateShapePredictorData(const ShapePredictorData& data, const std::string& name);

// Parses the `size` bytes of a serialised shape_predictor; `name` (the file) prefixes the
// errors. Throws "name: problem at byte N" for a truncated, corrupt or other file, for
// bytes after the predictor, and as validateShapePredictorData does. No size read from the
// bytes is allocated before it is checked against the bytes left.
ShapePredictorData parseDlibShapePredictor(const unsigned char* bytes, std::size_t size, const std::string& name);

}  // namespace phonoscope::trace::detail
