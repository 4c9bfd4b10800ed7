// A face that reads (issue 14): the 68-point landmark model, trained on real faces, reads
// the rendered mouth as the model shapes it. The phonetic sync of two spoken sentences
// (closures, rounded, spread and open vowels) is rendered front view at 640x480 to an
// H.264 clip and traced (trace::traceVideo); per frame, the
// traced inner opening (trace::innerOpenings) correlates with the model's own inner
// opening height (face::measureMouth) and the traced corner-to-corner width (dlib points
// 48, 54) with the model's width, on two identities drawn from seeds (face/identity.h),
// each rendered with its own palette as the render stage does (pipeline/render.cpp), and on
// a third drawn for neither. Issue 14 asks r >= 0.9 (opening) and r >= 0.95 (width), the
// floors held here (the face before the issue read at opening r -0.23 and 0.19).
// PHONOSCOPE_READING_DUMP=1 prints, per frame, both measures and the traced lip points
// (dlib 48..67) and keeps the clip in the test's temporary folder, to look at the frames.
#include "common/statistics.h"
#include "face/face_model.h"
#include "face/identity.h"
#include "face/measurements.h"
#include "face/mouth_model.h"
#include "render/render.h"
#include "speechmap/phonetic.h"
#include "speechmap/tracks.h"
#include "trace/trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <vector>

using namespace phonoscope;
namespace fs = std::filesystem;
namespace sm = phonoscope::speechmap;

namespace {

// Two GRID-like sentences, "bin blue at f two now" and "lay white with l nine soon", as
// an aligner would time them (ARPAbet, seconds), with pauses around and between them.
std::vector<sm::PhoneInterval> sentences() {
  const std::vector<std::pair<const char*, double>> timed = {
      {"sil", 0.30}, {"B", 0.06}, {"IH1", 0.08}, {"N", 0.06}, {"B", 0.07}, {"L", 0.06}, {"UW1", 0.16},
      {"AE1", 0.10}, {"T", 0.06}, {"EH1", 0.09}, {"F", 0.10}, {"T", 0.07}, {"UW1", 0.14}, {"N", 0.06},
      {"AW1", 0.26}, {"sil", 0.40}, {"L", 0.07}, {"EY1", 0.14}, {"W", 0.07}, {"AY1", 0.15}, {"T", 0.06},
      {"W", 0.06}, {"IH1", 0.07}, {"TH", 0.09}, {"EH1", 0.10}, {"L", 0.08}, {"N", 0.06}, {"AY1", 0.16},
      {"N", 0.07}, {"S", 0.10}, {"UW1", 0.17}, {"N", 0.08}, {"sil", 0.40}};
  std::vector<sm::PhoneInterval> phones;
  double t = 0;
  for (const auto& [phone, duration] : timed) {
    if (std::string(phone) != "sil") phones.push_back({t, t + duration, phone, ""});
    t += duration;
  }
  return phones;
}

// The phonetic sync of the sentences at 25 fps, with the table's own timing (as `sync`).
const sm::FrameTracks& sync() {
  static const sm::FrameTracks tracks = [] {
    const std::vector<sm::PhoneInterval> phones = sentences();
    const sm::VisemeTable& table = sm::defaultVisemeTable();
    const int frames = int(std::ceil(phones.back().end_s * 25.0)) + 10;
    return sm::sampleTracks(sm::phoneticTracks(phones, table, 25.0, frames, sm::timedOptions(table.timing, 25.0)),
                            25.0, frames, "phonetic");
  }();
  return tracks;
}

// The correlations the face must keep: the targets.
constexpr double kOpeningFloor = 0.9, kWidthFloor = 0.95;

struct Readings {
  std::vector<double> model_opening, model_width, traced_opening, traced_width;
  std::vector<std::vector<Eigen::Vector2d>> traced_lips;  // dlib points 48..67, for the dump
  int found = 0;
};

// Renders the sequence for `face` to a clip, traces it, and pairs the measures per frame.
Readings readFace(const face::Identity& identity, const trace::LandmarkModel& landmarks, const std::string& name) {
  const face::FaceModel face = face::identityFace(identity);
  const fs::path clip = fs::path(::testing::TempDir()) / ("phonoscope_reading_" + name + ".mp4");
  fs::remove(clip);
  render::ClipOptions options;  // front, 640x480, 4x MSAA
  options.fps = 25;
  options.frame_count = sync().frame_count;
  options.render.palette = face::identityPalette(identity);
  render::writeClip([&](int i) { return face::poseMesh(face, sm::snapshot(sync(), i)); }, options, clip.string());
  const trace::Trace traced = trace::traceVideo(clip.string(), landmarks);
  if (!std::getenv("PHONOSCOPE_READING_DUMP")) fs::remove(clip);  // kept to look at the frames
  const std::vector<double> openings = trace::innerOpenings(traced);
  const face::MouthModel mouth(face.rig);
  Readings r;
  for (int i = 0; i < sync().frame_count && i < int(traced.frames.size()); ++i) {
    const trace::TracedFrame& f = traced.frames[i];
    if (!f.found) continue;
    ++r.found;
    const face::MouthMeasures m = face::measureMouth(mouth, sm::snapshot(sync(), i));
    r.model_opening.push_back(m.height_mm);
    r.model_width.push_back(m.width_mm);
    r.traced_opening.push_back(openings[i]);
    r.traced_width.push_back((f.points[54] - f.points[48]).norm());
    r.traced_lips.emplace_back(f.points.begin() + 48, f.points.begin() + 68);
  }
  return r;
}

void expectReads(std::uint64_t seed, const std::string& name) {
  if (!fs::exists(trace::kDefaultLandmarkModel)) GTEST_SKIP() << trace::kDefaultLandmarkModel << " absent (libdlib-data)";
  static const trace::LandmarkModel landmarks;
  const Readings r = readFace(face::identityFromSeed(seed), landmarks, name);
  if (std::getenv("PHONOSCOPE_READING_DUMP"))
    for (size_t i = 0; i < r.model_opening.size(); ++i)
    {
      std::printf("%zu %.2f %.2f %.2f %.2f", i, r.model_opening[i], r.traced_opening[i], r.model_width[i], r.traced_width[i]);
      for (const Eigen::Vector2d& p : r.traced_lips[i]) std::printf(" %.1f %.1f", p.x(), p.y());
      std::printf("\n");
    }
  const double opening_r = common::pearson(r.model_opening, r.traced_opening);
  const double width_r = common::pearson(r.model_width, r.traced_width);
  std::printf("%s: face found on %d of %d frames; opening r = %.3f, width r = %.3f\n", name.c_str(), r.found,
              sync().frame_count, opening_r, width_r);
  EXPECT_EQ(r.found, sync().frame_count);
  EXPECT_GE(opening_r, kOpeningFloor);
  EXPECT_GE(width_r, kWidthFloor);
}

// The sync itself varies both measures, and independently enough to tell them apart: the
// mouth closes (/b/, /m/, pauses) and opens over 8 mm, the width moves over 5 mm.
TEST(FaceReading, TheSyncVariesOpeningAndWidth) {
  const face::MouthModel mouth(face::defaultFace().rig);
  std::vector<double> opening, width;
  int closed = 0;
  for (int i = 0; i < sync().frame_count; ++i) {
    const face::MouthMeasures m = face::measureMouth(mouth, sm::snapshot(sync(), i));
    opening.push_back(m.height_mm), width.push_back(m.width_mm);
    closed += m.height_mm < 1.0;
  }
  EXPECT_GE(closed, sync().frame_count / 10);
  EXPECT_GT(*std::max_element(opening.begin(), opening.end()), 8.0);
  EXPECT_GT(*std::max_element(width.begin(), width.end()) - *std::min_element(width.begin(), width.end()), 5.0);
  EXPECT_LT(std::abs(common::pearson(opening, width)), 0.8);
}

// Identity 0: the default face.
TEST(FaceReading, TheLandmarkModelReadsTheDefaultFace) { expectReads(0, "identity_0"); }

// Identity 11: among seeds 1..40 the face most elongated (7 % narrower, 5.5 % longer than
// the default: face_width 0.933, face_length 1.055), its lips 10 % thicker (1.10), its skin
// the lightest tone (0.06): it moves the mouth's place and size in the frame and the lips'
// contrast with the skin, what the landmark model reads.
TEST(FaceReading, TheLandmarkModelReadsANarrowLongFace) { expectReads(11, "identity_11"); }

// Identity 5, the one the render bench draws (bench/render): a face chosen for neither the
// sync nor the look of the mouth, to check that what reads on the two above is no tuning.
TEST(FaceReading, TheLandmarkModelReadsAThirdFace) { expectReads(5, "identity_5"); }

}  // namespace
