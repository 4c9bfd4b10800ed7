// Loading the landmark model (trace/module/landmark_model.h) as `phonoscope trace` does,
// with its cache present: the mapping, the checks and the detector's deserialisation; then
// the same with the first prediction, which faults in the leaf pages it touches. For
// comparison, the first use of all (the .dat parsed, the cache written) and dlib's own
// load (dlib::deserialize of the .dat while get_frontal_face_detector() decompresses its
// model on another thread), which the tracker did before the cache.
#include "image/video.h"
#include "trace/module/landmark_model.h"
#include "trace/trace.h"

#include <benchmark/benchmark.h>
#include <dlib/array2d.h>

#include <stdlib.h>

#include <filesystem>
#include <future>

namespace fs = std::filesystem;
namespace detail = phonoscope::trace::detail;

namespace {

const std::string kModel = phonoscope::trace::kDefaultLandmarkModel;

// False (the benchmark skipped) when the model or a cache folder is missing; else the cache
// is written if it was not there.
bool cachePresent(benchmark::State& state) {
  if (!fs::exists(kModel)) {
    state.SkipWithError((kModel + " not found").c_str());
    return false;
  }
  detail::loadLandmarkModel(kModel, detail::cacheDir());
  if (detail::loadLandmarkModel(kModel, detail::cacheDir()).source != detail::LandmarkModelSource::kCache) {
    state.SkipWithError("no cache folder (PHONOSCOPE_CACHE_DIR is empty, or the folder cannot be written)");
    return false;
  }
  return true;
}

void cached(benchmark::State& state) {
  if (!cachePresent(state)) return;
  for (auto _ : state) benchmark::DoNotOptimize(detail::loadLandmarkModel(kModel, detail::cacheDir()));
}

// The first frame of bbaf2n, grey, and the face the detector finds on it.
struct Face {
  dlib::array2d<unsigned char> frame;
  dlib::rectangle box;
};

bool gridFace(benchmark::State& state, Face& face) {
  const std::string clip = std::string(PHONOSCOPE_SHARED_DIR) + "/corpora/grid/bbaf2n.mpg";
  if (!fs::exists(clip)) {
    state.SkipWithError(("GRID clip not found: " + clip).c_str());
    return false;
  }
  phonoscope::image::VideoFormat format;
  format.grey = true;
  phonoscope::image::VideoReader video(clip, format);
  std::vector<std::uint8_t> pixels;
  video.next(pixels);
  face.frame.set_size(video.height(), video.width());
  std::copy(pixels.begin(), pixels.end(), &face.frame[0][0]);
  dlib::frontal_face_detector detector = detail::loadLandmarkModel(kModel, detail::cacheDir()).detector;
  const std::vector<dlib::rectangle> faces = detector(face.frame);
  if (faces.empty()) state.SkipWithError("no face on the first frame of bbaf2n");
  if (!faces.empty()) face.box = faces[0];
  return !faces.empty();
}

void cachedAndFirstPrediction(benchmark::State& state) {
  Face face;
  if (!cachePresent(state) || !gridFace(state, face)) return;
  for (auto _ : state) {
    const detail::LoadedLandmarkModel model = detail::loadLandmarkModel(kModel, detail::cacheDir());
    benchmark::DoNotOptimize(model.predictor(face.frame, face.box).part(62));
  }
}

void firstUse(benchmark::State& state) {
  if (!fs::exists(kModel)) return state.SkipWithError((kModel + " not found").c_str());
  std::string folder = (fs::temp_directory_path() / "phonoscope-bench-cache.XXXXXX").string();
  if (!::mkdtemp(folder.data())) return state.SkipWithError("mkdtemp failed");
  for (auto _ : state) {
    fs::remove(detail::landmarkCachePath(kModel, folder));
    benchmark::DoNotOptimize(detail::loadLandmarkModel(kModel, folder));
  }
  fs::remove_all(folder);
}

void dlibLoad(benchmark::State& state) {
  if (!fs::exists(kModel)) return state.SkipWithError((kModel + " not found").c_str());
  for (auto _ : state) {
    std::future<dlib::frontal_face_detector> detector =
        std::async(std::launch::async, [] { return dlib::get_frontal_face_detector(); });
    dlib::shape_predictor predictor;
    dlib::deserialize(kModel) >> predictor;
    benchmark::DoNotOptimize(detector.get());
  }
}

}  // namespace

BENCHMARK(cached)->Name("landmarkLoad/cached")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(cachedAndFirstPrediction)
    ->Name("landmarkLoad/cached_and_first_prediction")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(firstUse)->Name("landmarkLoad/first_use")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(dlibLoad)->Name("landmarkLoad/dlib")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
