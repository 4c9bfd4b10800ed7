// dlib's frontal face detector and 68-point shape predictor loaded in a few milliseconds,
// through a cache file, for the tracker (trace/module/tracker.cpp).
//
// dlib::deserialize takes 0.6-1 s on the 100 MB shape_predictor_68_face_landmarks.dat and
// dlib::get_frontal_face_detector() about 0.4 s, as it decompresses an embedded model. The
// first load parses the .dat with a fast reader (trace/module/shape_predictor_reader.h),
// writes the predictor's arrays and the detector's serialised bytes to a cache file
// (trace/module/landmark_cache_file.h) and maps it; later loads map and check the cache,
// deserialise the detector from it and predict from the mapping in place. The detector is
// exactly dlib's (the same serialised bytes) and the predictions are bit-identical to those
// of the dlib::shape_predictor that dlib::deserialize loads from the .dat.
#pragma once

#include "trace/module/mapped_shape_predictor.h"

#include <dlib/image_processing/frontal_face_detector.h>

#include <string>

namespace phonoscope::trace::detail {

enum class LandmarkModelSource {
  kCache,        // a valid cache was mapped
  kDatNewCache,  // the .dat was parsed, and the cache (re)written and mapped
  kDatInMemory,  // the .dat was parsed; with no cache, the predictor reads an in-memory copy
};

struct LoadedLandmarkModel {
  dlib::frontal_face_detector detector;
  MappedShapePredictor predictor;
  LandmarkModelSource source;
};

// The cache folder: $PHONOSCOPE_CACHE_DIR when set (empty: no cache), else
// $XDG_CACHE_HOME/phonoscope (when absolute, as the XDG specification asks), else
// $HOME/.cache/phonoscope; "" (no cache) without a home.
std::string cacheDir();

// The cache file of the .dat at `dat_path` in `cache_dir`: named after the .dat and a hash
// of its absolute path, so that two models of the same name do not take turns replacing it.
std::string landmarkCachePath(const std::string& dat_path, const std::string& cache_dir);

// Loads the model in `dat_path` from its cache in `cache_dir` or, when that cache is
// missing, stale or damaged, from the .dat, and then (re)writes the cache, creating
// `cache_dir` if need be. The cache never fails the load: when it cannot be written, the
// predictor reads an in-memory copy of what it would have held (67 MB of private memory
// rather than shared page cache). An empty `cache_dir` means no cache. Throws
// "dat_path: problem" when the .dat is missing, truncated, corrupt or not a shape predictor.
LoadedLandmarkModel loadLandmarkModel(const std::string& dat_path, const std::string& cache_dir);

}  // namespace phonoscope::trace::detail
