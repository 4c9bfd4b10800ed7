#include "trace/module/landmark_model.h"

#include "trace/module/shape_predictor_reader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <istream>
#include <memory>
#include <sstream>
#include <streambuf>
#include <utility>

namespace phonoscope::trace::detail {
namespace {

namespace fs = std::filesystem;

// Lets a std::istream read bytes in place.
class ByteRangeBuffer : public std::streambuf {
 public:
  ByteRangeBuffer(const char* data, std::size_t size) {
    char* begin = const_cast<char*>(data);  // the get area is only read
    setg(begin, begin, begin + size);
  }
};

dlib::frontal_face_detector deserializeDetector(const LandmarkCacheView& cache) {
  ByteRangeBuffer buffer(cache.detector, cache.detector_size);
  std::istream in(&buffer);
  dlib::frontal_face_detector detector;
  dlib::deserialize(detector, in);
  return detector;
}

// dlib's frontal face detector, serialised: decompressed (0.4 s) once per process.
const std::string& detectorBytes() {
  static const std::string bytes = [] {
    std::ostringstream out;
    dlib::serialize(dlib::get_frontal_face_detector(), out);
    return out.str();
  }();
  return bytes;
}

// The model in the cache bytes `data`, which `storage` keeps alive.
LoadedLandmarkModel modelFromCache(std::shared_ptr<const void> storage, const unsigned char* data, std::size_t size,
                                   const FileStamp& source, const std::string& name, LandmarkModelSource how) {
  const LandmarkCacheView cache = viewLandmarkCache(data, size, source, name);
  return {deserializeDetector(cache), MappedShapePredictor(std::move(storage), cache), how};
}

LoadedLandmarkModel mapCache(const std::string& cache_path, const FileStamp& source, LandmarkModelSource how) {
  // Only the tables are read at load; each leaf's page faults in when a prediction needs it.
  auto file = std::make_shared<const MappedFile>(cache_path, Prefault::kOnTouch);
  return modelFromCache(file, file->data(), file->size(), source, cache_path, how);
}

// The cache of the .dat at `dat_path`, whose stamp (taken as it is read) goes to `source`.
// The detector is decompressed on another thread while the .dat is parsed.
std::shared_ptr<const CacheBytes> encodeDat(const std::string& dat_path, FileStamp& source) {
  std::future<const std::string*> detector = std::async(std::launch::async, [] { return &detectorBytes(); });
  ShapePredictorData predictor;
  {
    const MappedFile dat(dat_path, Prefault::kAll);
    source = dat.stamp();
    predictor = parseDlibShapePredictor(dat.data(), dat.size(), dat_path);
  }
  return std::make_shared<const CacheBytes>(encodeLandmarkCache(predictor, *detector.get(), source, dat_path));
}

// Best effort: false when the cache cannot be written.
bool saveCache(const std::string& cache_path, const CacheBytes& bytes) {
  try {
    std::error_code ignored;
    fs::create_directories(fs::path(cache_path).parent_path(), ignored);
    writeLandmarkCache(cache_path, bytes);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// FNV-1a, 64 bits: a stable name for a path (std::hash may differ between builds).
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325u;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3u;
  return hash;
}

}  // namespace

std::string cacheDir() {
  if (const char* dir = std::getenv("PHONOSCOPE_CACHE_DIR")) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0] == '/') return std::string(xdg) + "/phonoscope";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/phonoscope";
  return "";
}

std::string landmarkCachePath(const std::string& dat_path, const std::string& cache_dir) {
  std::error_code error;
  fs::path absolute = fs::absolute(dat_path, error).lexically_normal();
  if (error) absolute = dat_path;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(absolute.string())));
  return (fs::path(cache_dir) / (absolute.filename().string() + "." + hash + ".cache")).string();
}

LoadedLandmarkModel loadLandmarkModel(const std::string& dat_path, const std::string& cache_dir) {
  const std::string cache_path = cache_dir.empty() ? "" : landmarkCachePath(dat_path, cache_dir);
  if (!cache_path.empty()) {
    try {
      return mapCache(cache_path, statFile(dat_path), LandmarkModelSource::kCache);
    } catch (const std::exception&) {
      // Missing, stale or damaged: made again below.
    }
  }
  FileStamp source;
  const std::shared_ptr<const CacheBytes> bytes = encodeDat(dat_path, source);
  if (!cache_path.empty() && saveCache(cache_path, *bytes)) {
    try {
      return mapCache(cache_path, source, LandmarkModelSource::kDatNewCache);  // shared page cache
    } catch (const std::exception&) {
      // Replaced meanwhile by another process's cache of another version of the .dat: use ours.
    }
  }
  return modelFromCache(bytes, bytes->data(), bytes->size(), source, dat_path, LandmarkModelSource::kDatInMemory);
}

}  // namespace phonoscope::trace::detail
