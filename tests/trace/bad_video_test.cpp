// Bad input for tracing: missing, empty, corrupt and faceless videos, frames without a
// face, a missing or wrong landmark model. Each gives a clear error naming the file.
#include "grid.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <fstream>
#include <random>
#include <unistd.h>

namespace fs = std::filesystem;
namespace keys = phonoscope::keys;
namespace trace = phonoscope::trace;

namespace {

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("phonoscope-trace-test-" + std::to_string(::getpid()) + "-" + name);
}

std::string traceError(const std::string& path) {
  try {
    trace::traceVideo(path, grid::model());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Writes frames as a motion-JPEG AVI at 25 fps.
void writeVideo(const fs::path& path, const std::vector<cv::Mat>& frames) {
  cv::VideoWriter out(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25,
                      frames.at(0).size());
  ASSERT_TRUE(out.isOpened());
  for (const cv::Mat& f : frames) out.write(f);
}

}  // namespace

TEST(BadVideo, MissingEmptyAndCorruptFiles) {
  EXPECT_EQ(traceError("/nonexistent/clip.mpg"), "/nonexistent/clip.mpg: video not found");
  fs::path empty = temp("empty.mpg"), corrupt = temp("corrupt.mpg");
  std::ofstream{empty};
  std::ofstream out(corrupt, std::ios::binary);
  std::mt19937 rng(3);
  for (int i = 0; i < 50000; ++i) out.put(char(rng()));
  out.close();
  EXPECT_EQ(traceError(empty.string()), empty.string() + ": empty file (zero-length video)");
  std::string e = traceError(corrupt.string());
  EXPECT_EQ(e.rfind(corrupt.string() + ": ", 0), 0u) << e;
  EXPECT_TRUE(e.find("not a video ffmpeg reads") != std::string::npos || e.find("has no frames") != std::string::npos) << e;
  fs::remove(empty);
  fs::remove(corrupt);
}

TEST(BadVideo, NoFaceIsAnErrorNotAnEmptyTrace) {
  std::vector<cv::Mat> frames;
  std::mt19937 rng(4);
  for (int i = 0; i < 10; ++i) {
    cv::Mat f(288, 360, CV_8UC3);
    cv::randu(f, 0, 255);
    cv::GaussianBlur(f, f, {9, 9}, 3);
    frames.push_back(f);
  }
  fs::path path = temp("noface.avi");
  writeVideo(path, frames);
  EXPECT_EQ(traceError(path.string()), path.string() + ": no face found on any of its 10 frames");
  fs::remove(path);
}

TEST(BadVideo, FramesWithoutAFaceAreSkippedNeverInvented) {
  SKIP_WITHOUT_GRID();
  // GRID frames 0-9, five blank frames, GRID frames 10-19.
  cv::VideoCapture in(grid::clip("bbaf2n"));
  std::vector<cv::Mat> frames;
  cv::Mat f;
  for (int i = 0; i < 20 && in.read(f); ++i) {
    if (i == 10)
      for (int k = 0; k < 5; ++k) frames.push_back(cv::Mat(f.size(), f.type(), cv::Scalar(128, 128, 128)));
    frames.push_back(f.clone());
  }
  fs::path path = temp("gap.avi");
  writeVideo(path, frames);
  trace::Trace trace = trace::traceVideo(path.string(), grid::model());
  try {  // the written video has no sound: no accents to key at
    trace::videoAccentFrames(path.string());
    ADD_FAILURE() << "accents from a silent video";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("no sound track"), std::string::npos) << e.what();
  }
  fs::remove(path);
  EXPECT_EQ(trace::frameRanges(trace::framesWithoutFace(trace)), "10-14");
  EXPECT_TRUE(trace.frames[15].detected);  // found again by a fresh detection
  // After the gap the mouth is where it is on the original clip's frame.
  const trace::Trace& original = grid::trace("bbaf2n");
  for (int i = 48; i < 68; ++i) EXPECT_LT((trace.frames[17].points[i] - original.frames[12].points[i]).norm(), 2.0) << i;
  keys::KeySet keys = trace::keysFromTrace(trace, trace::allFaceFrames(trace));
  EXPECT_EQ(keys.keys.size(), 20u);
}

TEST(BadVideo, MissingLandmarkModelNamesTheDebianPackage) {
  try {
    trace::LandmarkModel m("/nonexistent/shape_predictor.dat");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/shape_predictor.dat: landmark model not found", 0), 0u);
    EXPECT_NE(std::string(e.what()).find("libdlib-data"), std::string::npos) << e.what();
  }
  fs::path wrong = temp("model.dat");
  std::ofstream(wrong) << "not a model";
  try {
    trace::LandmarkModel m(wrong.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(wrong.string() + ": not a dlib shape predictor model", 0), 0u) << e.what();
  }
  fs::remove(wrong);
}
