// The landmark model's fast load (trace/module/landmark_model.h): the reader decodes
// exactly what dlib::deserialize does; predictions from the cache, mapped or in memory, are
// bit-identical to dlib::shape_predictor's, on a synthetic image and on GRID frames; the
// cache makes a round trip; truncated or damaged input is refused (the .dat) or replaced
// (the cache); the cache folder follows the environment; the tracker module keeps its
// errors; loading again is cheap, and loads at the same time are safe.
#include "grid.h"

#include "image/video.h"
#include "trace/module/landmark_cache_file.h"
#include "trace/module/landmark_model.h"
#include "trace/module/mapped_file.h"
#include "trace/module/shape_predictor_reader.h"

#include <dlib/array2d.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <thread>

namespace fs = std::filesystem;
namespace trace = phonoscope::trace;
using namespace phonoscope::trace::detail;

namespace {

const std::string kModel = trace::kDefaultLandmarkModel;

#define SKIP_WITHOUT_MODEL() \
  if (!fs::exists(kModel)) GTEST_SKIP() << kModel << " is not installed (Debian's libdlib-data)"

template <class T>
std::vector<char> serialized(const T& item) {
  std::vector<char> bytes;
  dlib::serialize(bytes) << item;
  return bytes;
}

// What dlib::serialize writes for a shape_predictor holding `data` (shape_predictor.h).
std::vector<char> serializedLikeDlib(const ShapePredictorData& data) {
  std::vector<char> bytes;
  dlib::serialize(bytes) << 1 << data.initial_shape << data.forests << data.anchor_idx << data.deltas;
  return bytes;
}

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// Replaces the file (never in place: a mapping of it may be alive) by one with a byte changed.
void replaceWithFlippedByte(const std::string& path, std::size_t offset) {
  std::vector<char> bytes = readBytes(path);
  bytes.at(offset) = char(bytes[offset] ^ 0x5A);
  writeBytes(path + ".new", bytes);
  fs::rename(path + ".new", path);
}

ShapePredictorData parseBytes(const std::vector<char>& bytes) {
  return parseDlibShapePredictor(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "bytes");
}

// A fresh folder, removed with everything in it at the end.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "phonoscope-landmark-test.XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

// Sets (or, with nullopt, unsets) an environment variable for its lifetime.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    set(value);
  }
  ~ScopedEnv() { set(old_); }

 private:
  void set(const std::optional<std::string>& value) {
    value ? ::setenv(name_, value->c_str(), 1) : ::unsetenv(name_);
  }
  const char* name_;
  std::optional<std::string> old_;
};

// A two-point predictor with two cascade levels of two depth-1 trees: small enough to
// truncate and corrupt at every byte.
dlib::shape_predictor tinyPredictor() {
  dlib::matrix<float, 0, 1> shape(4);
  shape = 0.25f, 0.5f, 0.75f, 0.5f;
  std::vector<std::vector<dlib::impl::regression_tree>> forests(2);
  for (auto& forest : forests) {
    for (int t = 0; t < 2; ++t) {
      dlib::impl::regression_tree tree;
      tree.splits.push_back({static_cast<unsigned long>(t), 2, 3.5f - t});
      for (float offset : {-0.01f, 0.02f}) {
        dlib::matrix<float, 0, 1> leaf(4);
        leaf = offset, -offset, 2 * offset, 1e-30f;
        tree.leaf_values.push_back(leaf);
      }
      forest.push_back(tree);
    }
  }
  const std::vector<std::vector<dlib::vector<float, 2>>> pixels(2, {{0.2f, 0.45f}, {0.8f, 0.6f}, {0.5f, -0.1f}});
  return dlib::shape_predictor(shape, forests, pixels);
}

// A grey image with enough structure for the predictor's pixel tests to branch.
dlib::array2d<unsigned char> syntheticImage() {
  dlib::array2d<unsigned char> image(240, 320);
  for (long y = 0; y < image.nr(); ++y)
    for (long x = 0; x < image.nc(); ++x) {
      const long face = (x - 160) * (x - 160) / 2 + (y - 120) * (y - 120);
      image[y][x] = static_cast<unsigned char>(face < 4000 ? 40 + (x * 7 + y * 3) % 90 : (x * x + 3 * y * y) % 251);
    }
  return image;
}

// Boxes around, off and across the edge of the synthetic image.
const std::vector<dlib::rectangle> kSyntheticBoxes = {dlib::rectangle(100, 60, 220, 180),
                                                      dlib::rectangle(0, 0, 90, 90),
                                                      dlib::rectangle(250, 170, 340, 260),
                                                      dlib::rectangle(-40, 150, 60, 250)};

// Both predictions, every part's x and y.
void expectSameShape(const dlib::full_object_detection& want, const dlib::full_object_detection& got,
                     const std::string& where) {
  ASSERT_EQ(want.get_rect(), got.get_rect()) << where;
  ASSERT_EQ(want.num_parts(), got.num_parts()) << where;
  for (unsigned long part = 0; part < want.num_parts(); ++part) {
    EXPECT_EQ(want.part(part).x(), got.part(part).x()) << where << " part " << part;
    EXPECT_EQ(want.part(part).y(), got.part(part).y()) << where << " part " << part;
  }
}

void expectSamePredictions(const dlib::shape_predictor& expected, const MappedShapePredictor& actual) {
  ASSERT_EQ(expected.num_parts(), actual.num_parts());
  const dlib::array2d<unsigned char> image = syntheticImage();
  for (const dlib::rectangle& box : kSyntheticBoxes) expectSameShape(expected(image, box), actual(image, box), "box");
}

std::string errorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// ---- The reader, on the small predictor: exact decoding, every truncation, every corruption ----

TEST(ShapePredictorReader, ReadsTheTinyPredictorExactly) {
  const std::vector<char> bytes = serialized(tinyPredictor());
  EXPECT_EQ(serializedLikeDlib(parseBytes(bytes)), bytes);
}

TEST(ShapePredictorReader, RefusesEveryTruncation) {
  const std::vector<char> bytes = serialized(tinyPredictor());
  for (std::size_t size = 0; size < bytes.size(); ++size)
    EXPECT_THROW(parseBytes({bytes.begin(), bytes.begin() + long(size)}), std::runtime_error) << "size " << size;
}

TEST(ShapePredictorReader, CorruptBytesAreRefusedOrDecodedLikeDlib) {
  const std::vector<char> bytes = serialized(tinyPredictor());
  for (std::size_t offset = 0; offset < bytes.size(); ++offset)
    for (int mask : {0x01, 0x80, 0xFF}) {
      std::vector<char> corrupt = bytes;
      corrupt[offset] = char(corrupt[offset] ^ mask);
      try {
        const ShapePredictorData data = parseBytes(corrupt);
        dlib::shape_predictor expected;
        dlib::deserialize(corrupt) >> expected;
        EXPECT_EQ(serializedLikeDlib(data), serialized(expected)) << "offset " << offset << " mask " << mask;
      } catch (const std::runtime_error&) {
        // Refused: fine. Any other exception fails the test.
      }
    }
}

TEST(ShapePredictorReader, RefusesHugeCountsWithoutAllocating) {
  // Version 1, then a column vector claiming 2^40 rows.
  EXPECT_NE(errorOf([] { parseBytes({1, 1, char(0x86), 0, 0, 0, 0, 0, 1, char(0x81), 1}); })
                .find("matrix size exceeds the bytes left"),
            std::string::npos);
  // Version 1, an empty shape in the current format, then 2^56 forests.
  EXPECT_NE(errorOf([] { parseBytes({1, 1, 1, 0, char(0x81), 1, 8, 0, 0, 0, 0, 0, 0, 0, 1}); })
                .find("exceeds the bytes left"),
            std::string::npos);
}

// ---- The cache of the small predictor ----

namespace {

const FileStamp kStamp{1234, 5678};

CacheBytes copyOf(const CacheBytes& bytes, std::size_t size) {
  CacheBytes copy(size);
  std::copy(bytes.data(), bytes.data() + std::min(size, bytes.size()), copy.data());
  return copy;
}

std::string viewError(const CacheBytes& bytes) {
  return errorOf([&] { viewLandmarkCache(bytes.data(), bytes.size(), kStamp, "cache"); });
}

class TinyModelCache : public ::testing::Test {
 protected:
  void SetUp() override { writeBytes(dat_path_, dat_bytes_); }
  CacheBytes encode(const ShapePredictorData& data) const {
    return encodeLandmarkCache(data, std::string(64, 'd'), kStamp, "cache");
  }
  LandmarkModelSource load() const { return loadLandmarkModel(dat_path_, cache_dir_).source; }

  TempDir dir_;
  const std::vector<char> dat_bytes_ = serialized(tinyPredictor());
  const std::string dat_path_ = dir_.file("tiny.dat");
  const std::string cache_dir_ = dir_.file("cache");
  const std::string cache_path_ = landmarkCachePath(dat_path_, cache_dir_);
  const dlib::shape_predictor reference_ = tinyPredictor();
};

}  // namespace

TEST_F(TinyModelCache, RoundTripPredictsLikeDlib) {
  const LoadedLandmarkModel first = loadLandmarkModel(dat_path_, cache_dir_);
  EXPECT_EQ(first.source, LandmarkModelSource::kDatNewCache);
  EXPECT_TRUE(fs::is_regular_file(cache_path_));
  const LoadedLandmarkModel second = loadLandmarkModel(dat_path_, cache_dir_);
  EXPECT_EQ(second.source, LandmarkModelSource::kCache);
  expectSamePredictions(reference_, first.predictor);
  expectSamePredictions(reference_, second.predictor);
  EXPECT_EQ(serialized(second.detector), serialized(dlib::get_frontal_face_detector()));
}

TEST_F(TinyModelCache, RefusesEveryDamagedByteBeforeTheLeavesAndEveryTruncation) {
  const CacheBytes good = encode(parseBytes(dat_bytes_));
  const LandmarkCacheView view = viewLandmarkCache(good.data(), good.size(), kStamp, "cache");
  const auto leaves = std::size_t(reinterpret_cast<const unsigned char*>(view.leaves) - good.data());
  ASSERT_EQ(good.size() - leaves, 2 * 2 * 2 * 4 * sizeof(float));
  for (std::size_t offset = 0; offset < good.size(); ++offset) {
    CacheBytes damaged = copyOf(good, good.size());
    damaged.data()[offset] ^= 0x5A;
    if (offset < leaves) {
      EXPECT_NE(viewError(damaged), "") << "offset " << offset;
    } else {  // leaf values are not checksummed, by design: any value is safe to predict with
      const LandmarkCacheView accepted = viewLandmarkCache(damaged.data(), damaged.size(), kStamp, "cache");
      MappedShapePredictor(nullptr, accepted)(syntheticImage(), kSyntheticBoxes[0]);
    }
  }
  for (std::size_t size = 0; size < good.size(); ++size)
    EXPECT_THROW(viewLandmarkCache(good.data(), size, kStamp, "cache"), std::runtime_error) << "size " << size;
  EXPECT_NE(viewError(copyOf(good, good.size() + 1)).find("size does not match"), std::string::npos);
  EXPECT_NE(errorOf([&] { viewLandmarkCache(good.data(), good.size(), FileStamp{1234, 5679}, "cache"); })
                .find("made from another version of the model file"),
            std::string::npos);
}

TEST_F(TinyModelCache, RefusesOutOfRangeIndicesEvenWithAValidChecksum) {
  const ShapePredictorData good = parseBytes(dat_bytes_);
  ShapePredictorData data = good;
  data.forests[1][0].splits[0].idx2 = 3;  // level 1 has pixels 0..2
  EXPECT_NE(viewError(encode(data)).find("split refers to a feature pixel that does not exist"), std::string::npos);
  data = good;
  data.anchor_idx[0][1] = 2;  // the shape has points 0 and 1
  EXPECT_NE(viewError(encode(data)).find("anchor is not a point of the shape"), std::string::npos);
  data = good;  // three leaves: a tree that is not complete
  data.forests[0][1].splits.push_back(data.forests[0][1].splits[0]);
  data.forests[0][1].leaf_values.push_back(data.forests[0][1].leaf_values[0]);
  EXPECT_NE(viewError(encode(data)).find("regression tree is not complete"), std::string::npos);
  data = good;  // one coordinate: an odd shape size
  for (auto& forest : data.forests)
    for (auto& tree : forest)
      for (auto& leaf : tree.leaf_values) leaf = dlib::rowm(leaf, dlib::range(0, 0));
  data.initial_shape = dlib::rowm(data.initial_shape, dlib::range(0, 0));
  EXPECT_NE(viewError(encode(data)).find("shape size is zero or odd"), std::string::npos);
}

TEST_F(TinyModelCache, RefusesAMisalignedCache) {
  const CacheBytes good = encode(parseBytes(dat_bytes_));
  CacheBytes shifted(good.size() + 4);
  std::copy(good.data(), good.data() + good.size(), shifted.data() + 4);
  EXPECT_THROW(viewLandmarkCache(shifted.data() + 4, good.size(), kStamp, "cache"), std::runtime_error);
}

TEST_F(TinyModelCache, DamagedCacheIsMadeAgain) {
  ASSERT_EQ(load(), LandmarkModelSource::kDatNewCache);
  replaceWithFlippedByte(cache_path_, 20);
  const LoadedLandmarkModel again = loadLandmarkModel(dat_path_, cache_dir_);
  EXPECT_EQ(again.source, LandmarkModelSource::kDatNewCache);
  expectSamePredictions(reference_, again.predictor);
  EXPECT_EQ(load(), LandmarkModelSource::kCache);
}

TEST_F(TinyModelCache, StaleCacheIsMadeAgain) {
  ASSERT_EQ(load(), LandmarkModelSource::kDatNewCache);
  const struct timespec times[2] = {{0, UTIME_OMIT}, {1234567890, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, dat_path_.c_str(), times, 0), 0);
  EXPECT_EQ(load(), LandmarkModelSource::kDatNewCache);
  EXPECT_EQ(load(), LandmarkModelSource::kCache);
}

TEST_F(TinyModelCache, NoCacheOrAnUnwritableOnePredictsFromMemory) {
  const std::string blocker = dir_.file("not_a_folder");
  writeBytes(blocker, {'x'});
  for (const std::string& cache_dir : {blocker + "/phonoscope", std::string()}) {
    const LoadedLandmarkModel model = loadLandmarkModel(dat_path_, cache_dir);
    EXPECT_EQ(model.source, LandmarkModelSource::kDatInMemory);
    expectSamePredictions(reference_, model.predictor);
  }
  fs::create_directories(cache_path_);  // a folder where the cache file goes
  EXPECT_EQ(load(), LandmarkModelSource::kDatInMemory);
}

TEST_F(TinyModelCache, TruncatedDatIsRefusedAndNoCacheWritten) {
  writeBytes(dat_path_, {dat_bytes_.begin(), dat_bytes_.end() - 1});
  EXPECT_EQ(errorOf([&] { load(); }).rfind(dat_path_ + ": truncated", 0), 0u);
  EXPECT_FALSE(fs::exists(cache_path_));
}

TEST_F(TinyModelCache, SameNamedModelsInOtherFoldersHaveTheirOwnCache) {
  fs::create_directories(dir_.file("other"));
  const std::string other = dir_.file("other/tiny.dat");
  writeBytes(other, dat_bytes_);
  EXPECT_NE(landmarkCachePath(other, cache_dir_), cache_path_);
  EXPECT_EQ(landmarkCachePath(dir_.file("other/../tiny.dat"), cache_dir_), cache_path_);
  ASSERT_EQ(load(), LandmarkModelSource::kDatNewCache);
  EXPECT_EQ(loadLandmarkModel(other, cache_dir_).source, LandmarkModelSource::kDatNewCache);
  EXPECT_EQ(load(), LandmarkModelSource::kCache);
}

TEST_F(TinyModelCache, TemporariesOfKilledWritersAreRemoved) {
  fs::create_directories(cache_dir_);
  const std::string prefix = "." + fs::path(cache_path_).filename().string() + ".tmp";
  pid_t dead = ::fork();  // a process id that is surely free: a child that has been reaped
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string stale = cache_dir_ + "/" + prefix + std::to_string(dead) + ".AbCdEf";
  const std::string live = cache_dir_ + "/" + prefix + std::to_string(::getppid()) + ".AbCdEf";
  writeBytes(stale, {'x'});
  writeBytes(live, {'x'});
  ASSERT_EQ(load(), LandmarkModelSource::kDatNewCache);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));  // its writer may still be at work
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(cache_dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2u);  // the cache and the live writer's temporary
}

TEST_F(TinyModelCache, LoadsAtTheSameTimeAllSucceed) {
  std::vector<std::thread> threads;
  std::vector<int> sources(4, -1);
  for (std::size_t i = 0; i < sources.size(); ++i)
    threads.emplace_back([&, i] { sources[i] = int(loadLandmarkModel(dat_path_, cache_dir_).source); });
  for (std::thread& t : threads) t.join();
  for (int source : sources) EXPECT_NE(source, int(LandmarkModelSource::kDatInMemory));
  EXPECT_EQ(load(), LandmarkModelSource::kCache);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(cache_dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary left
}

// ---- The cache folder ----

TEST(LandmarkCacheDir, FollowsTheEnvironment) {
  ScopedEnv home("HOME", "/home/actor");
  ScopedEnv xdg("XDG_CACHE_HOME", std::nullopt);
  {
    ScopedEnv dir("PHONOSCOPE_CACHE_DIR", "/tmp/models");
    EXPECT_EQ(cacheDir(), "/tmp/models");
  }
  {
    ScopedEnv dir("PHONOSCOPE_CACHE_DIR", "");
    EXPECT_EQ(cacheDir(), "");  // no cache
  }
  ScopedEnv dir("PHONOSCOPE_CACHE_DIR", std::nullopt);
  EXPECT_EQ(cacheDir(), "/home/actor/.cache/phonoscope");
  {
    ScopedEnv set("XDG_CACHE_HOME", "/var/cache/actor");
    EXPECT_EQ(cacheDir(), "/var/cache/actor/phonoscope");
  }
  for (const char* ignored : {"", "relative/cache"}) {
    ScopedEnv set("XDG_CACHE_HOME", std::string(ignored));
    EXPECT_EQ(cacheDir(), "/home/actor/.cache/phonoscope") << ignored;
  }
  ScopedEnv no_home("HOME", std::nullopt);
  EXPECT_EQ(cacheDir(), "");
}

// ---- The tracker module: its errors, and loading again ----

TEST(TrackerModel, ErrorsNameTheFileAndTheProblem) {
  TempDir dir;
  ScopedEnv cache("PHONOSCOPE_CACHE_DIR", dir.file("cache"));
  auto error = [](const std::string& path) { return errorOf([&] { trace::LandmarkModel model(path); }); };
  EXPECT_EQ(error(dir.path()), dir.path() + ": landmark model is not a file");
  const std::vector<char> tiny = serialized(tinyPredictor());
  writeBytes(dir.file("tiny.dat"), tiny);
  EXPECT_EQ(error(dir.file("tiny.dat")),
            dir.file("tiny.dat") + ": the model has 2 points, tracing needs dlib's 68-point layout");
  writeBytes(dir.file("short.dat"), {tiny.begin(), tiny.begin() + 20});
  const std::string truncated = error(dir.file("short.dat"));
  EXPECT_EQ(truncated.rfind(dir.file("short.dat") + ": not a dlib shape predictor model (", 0), 0u) << truncated;
  EXPECT_NE(truncated.find(" at byte "), std::string::npos) << truncated;
  writeBytes(dir.file("empty.dat"), {});
  EXPECT_EQ(error(dir.file("empty.dat")), dir.file("empty.dat") + ": not a dlib shape predictor model (empty file)");
}

TEST(TrackerModel, LoadingAgainIsCheap) {
  SKIP_WITHOUT_MODEL();
  ScopedEnv cache("PHONOSCOPE_CACHE_DIR", "");  // the slowest load: the .dat parsed, held in memory
  const trace::LandmarkModel first;
  const auto start = std::chrono::steady_clock::now();
  const trace::LandmarkModel second;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.1) << "the second load of a model held by another";
}

// ---- The real 68-point model, against dlib's own load and prediction ----

namespace {

const dlib::shape_predictor& dlibPredictor() {
  static const dlib::shape_predictor predictor = [] {
    dlib::shape_predictor p;
    dlib::deserialize(kModel) >> p;
    return p;
  }();
  return predictor;
}

// The model through the user's cache folder, as `phonoscope trace` loads it (the first
// run of all writes the cache).
const LoadedLandmarkModel& cachedModel() {
  static const LoadedLandmarkModel model = loadLandmarkModel(kModel, cacheDir());
  return model;
}

// The detected box, shifted, shrunk, grown, and pushed half off the frame.
std::vector<dlib::rectangle> boxesAround(const dlib::rectangle& face) {
  const dlib::point centre = dlib::center(face);
  return {face,
          dlib::translate_rect(face, 7, -5),
          dlib::translate_rect(face, -11, 9),
          dlib::centered_rect(centre, face.width() * 4 / 5, face.height() * 4 / 5),
          dlib::centered_rect(centre, face.width() * 5 / 4, face.height() * 5 / 4),
          dlib::translate_rect(face, -face.left() - face.width() / 2, 0)};
}

// Every `step`-th grey frame of a clip, as the project's video reader delivers it.
std::vector<dlib::array2d<unsigned char>> greyFrames(const std::string& path, int step) {
  phonoscope::image::VideoFormat format;
  format.grey = true;
  phonoscope::image::VideoReader video(path, format);
  std::vector<dlib::array2d<unsigned char>> frames;
  std::vector<std::uint8_t> pixels;
  for (int n = 0; video.next(pixels); ++n) {
    if (n % step != 0) continue;
    frames.emplace_back(video.height(), video.width());
    std::copy(pixels.begin(), pixels.end(), &frames.back()[0][0]);
  }
  return frames;
}

}  // namespace

// What the reader decodes, serialised again by dlib, is the file byte for byte.
TEST(RealLandmarkModel, ReaderMatchesDlibByteForByte) {
  SKIP_WITHOUT_MODEL();
  const MappedFile dat(kModel, Prefault::kAll);
  const std::vector<char> again = serializedLikeDlib(parseDlibShapePredictor(dat.data(), dat.size(), kModel));
  ASSERT_EQ(again.size(), dat.size());
  EXPECT_TRUE(std::equal(again.begin(), again.end(), reinterpret_cast<const char*>(dat.data())));
}

// 5 clips x 12 frames x 6 boxes around the face found on the clip's first frame, each
// predicted by dlib and from the mapped cache: 360 predictions compared part by part (the
// in-memory cache holds the same bytes: TinyModelCache).
TEST(RealLandmarkModel, PredictsLikeDlibOnGridFrames) {
  SKIP_WITHOUT_MODEL();
  SKIP_WITHOUT_GRID();
  dlib::frontal_face_detector detector = cachedModel().detector;  // a copy: detection uses scratch memory
  std::size_t compared = 0;
  for (const char* clip : {"bbaf2n", "lbax4n", "pwij3p", "sbwe5n", "swiz3n"}) {
    const auto frames = greyFrames(grid::clip(clip), 6);
    ASSERT_EQ(frames.size(), 13u) << clip;
    const std::vector<dlib::rectangle> faces = detector(frames[0]);
    ASSERT_FALSE(faces.empty()) << clip;
    for (std::size_t f = 0; f < 12; ++f) {
      for (const dlib::rectangle& box : boxesAround(faces[0])) {
        const std::string where = std::string(clip) + " frame " + std::to_string(6 * f);
        expectSameShape(dlibPredictor()(frames[f], box), cachedModel().predictor(frames[f], box), where);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 360u);
}

// Written, mapped, damaged, made again from the .dat, mapped again.
TEST(RealLandmarkModel, CacheRoundTripAndDamagedCacheMadeAgain) {
  SKIP_WITHOUT_MODEL();
  TempDir dir;
  const LoadedLandmarkModel first = loadLandmarkModel(kModel, dir.path());
  EXPECT_EQ(first.source, LandmarkModelSource::kDatNewCache);
  const LoadedLandmarkModel second = loadLandmarkModel(kModel, dir.path());
  EXPECT_EQ(second.source, LandmarkModelSource::kCache);
  EXPECT_TRUE(serialized(second.detector) == serialized(dlib::get_frontal_face_detector()));
  expectSamePredictions(dlibPredictor(), first.predictor);
  expectSamePredictions(dlibPredictor(), second.predictor);
  replaceWithFlippedByte(landmarkCachePath(kModel, dir.path()), 100000);  // within the splits
  const LoadedLandmarkModel repaired = loadLandmarkModel(kModel, dir.path());
  EXPECT_EQ(repaired.source, LandmarkModelSource::kDatNewCache);
  expectSamePredictions(dlibPredictor(), repaired.predictor);
  EXPECT_EQ(loadLandmarkModel(kModel, dir.path()).source, LandmarkModelSource::kCache);
}

TEST(RealLandmarkModel, TruncatedDatIsRefused) {
  SKIP_WITHOUT_MODEL();
  const MappedFile dat(kModel, Prefault::kAll);
  for (std::size_t size : {std::size_t{1}, std::size_t{1000}, dat.size() / 2, dat.size() - 1})
    EXPECT_EQ(errorOf([&] { parseDlibShapePredictor(dat.data(), size, kModel); }).rfind(kModel + ": ", 0), 0u)
        << "size " << size;
  // An interrupted download, through the tracker.
  TempDir dir;
  ScopedEnv cache("PHONOSCOPE_CACHE_DIR", dir.file("cache"));
  std::ofstream(dir.file("half.dat"), std::ios::binary).write(reinterpret_cast<const char*>(dat.data()), 5000000);
  const std::string error = errorOf([&] { trace::LandmarkModel model(dir.file("half.dat")); });
  EXPECT_EQ(error.rfind(dir.file("half.dat") + ": not a dlib shape predictor model (", 0), 0u) << error;
  EXPECT_FALSE(fs::exists(dir.file("cache")) && !fs::is_empty(dir.file("cache")));
}
