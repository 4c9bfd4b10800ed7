// Real keys: the GRID clips (Cooke et al. 2006) traced with dlib's 68 points (fitting/
// trace.h), every frame a key, fitted through the neutral key and head-motion
// compensation. Skipped, saying so, when the clips are absent.
#include "fitting/fit.h"
#include "trace/trace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <numeric>

namespace phonoscope::fitting {
namespace {

std::string gridFolder() { return PHONOSCOPE_SHARED_DIR "/corpora/grid"; }
std::string clip(const std::string& name) { return gridFolder() + "/" + name + ".mpg"; }

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

// Each clip traced once per test binary (the landmark model loads in about a second).
const keys::KeySet& tracedKeys(const std::string& name) {
  static const trace::LandmarkModel landmarks;
  static std::map<std::string, keys::KeySet> keys;
  auto it = keys.find(name);
  if (it == keys.end()) {
    trace::Trace trace = trace::traceVideo(clip(name), landmarks);
    it = keys.emplace(name, trace::keysFromTrace(trace, trace::allFaceFrames(trace))).first;
  }
  return it->second;
}

#define SKIP_WITHOUT_GRID()                                 \
  if (!std::filesystem::exists(clip("bbaf2n")))             \
  GTEST_SKIP() << "GRID clips not found in " << gridFolder()

TEST(RealKeys, GridClipsFitWithinFivePercentEveryKeyConverged) {
  SKIP_WITHOUT_GRID();
  for (const char* name : {"bbaf2n", "lbax4n", "pwij3p", "sbwe5n", "swiz3n"}) {
    SCOPED_TRACE(name);
    const keys::KeySet& keys = tracedKeys(name);
    FitResult fit = fitKeys(keys, model(), FitOptions{}, clip(name));
    EXPECT_EQ(fit.mapping, Mapping::kNeutral);
    EXPECT_EQ(fit.summary.unconverged, 0);
    for (const KeyFit& k : fit.keys) EXPECT_TRUE(k.converged) << "frame " << k.frame << ": " << k.problem;
    EXPECT_LT(fit.summary.median_residual_pct, 5.0);
    std::cout << name << ": " << fit.keys.size() << " keys, neutral frame " << *fit.neutral_frame
              << ", residual median " << fit.summary.median_residual_pct << " %, worst "
              << fit.summary.worst_residual_pct << " % (frame " << fit.summary.worst_frame << "), "
              << fit.summary.mean_iterations << " iterations a key\n";
  }
}

// The actor's lips are not the model's: fitting the displacement from the neutral key
// (the default) rather than the mapped points themselves removes that difference.
TEST(RealKeys, DisplacementsFromTheNeutralFitBetterThanMappedPoints) {
  SKIP_WITHOUT_GRID();
  const keys::KeySet& keys = tracedKeys("pwij3p");
  FitOptions absolute;
  absolute.space.relative_to_neutral = false;
  FitResult relative = fitKeys(keys, model(), FitOptions{}, "pwij3p"), mapped = fitKeys(keys, model(), absolute, "pwij3p");
  std::cout << "pwij3p median residual: " << relative.summary.median_residual_pct << " % relative to the neutral, "
            << mapped.summary.median_residual_pct << " % as mapped\n";
  EXPECT_LT(relative.summary.median_residual_pct, 0.5 * mapped.summary.median_residual_pct);
}

// Against frames annotated by eye (tests/trace): the jaw the fit finds is open on
// the open vowels of bbaf2n and shut in the final silence.
TEST(RealKeys, FittedJawOpensOnTheVowelsAndShutsInSilence) {
  SKIP_WITHOUT_GRID();
  const keys::KeySet& keys = tracedKeys("bbaf2n");
  FitResult fit = fitKeys(keys, model(), FitOptions{}, "bbaf2n");
  auto jawAt = [&](std::initializer_list<int> frames) {
    double sum = 0;
    for (int f : frames)
      for (const KeyFit& k : fit.keys)
        if (k.frame == f) sum += k.tensions.at("jaw");
    return sum / frames.size();
  };
  const double open = jawAt({36, 37, 49, 50}), closed = jawAt({67, 68, 69, 70, 71, 72, 73, 74});
  std::cout << "bbaf2n jaw: open vowels " << open << ", final silence " << closed << "\n";
  EXPECT_GT(open, closed + 0.1);
  EXPECT_LT(closed, 0.05);
}

TEST(RealKeys, SmoothingKeepsTheFitAndStillConverges) {
  SKIP_WITHOUT_GRID();
  const keys::KeySet& keys = tracedKeys("bbaf2n");
  FitOptions smooth;
  smooth.smooth_weight = 2.0;
  FitResult plain = fitKeys(keys, model(), FitOptions{}, "bbaf2n"), smoothed = fitKeys(keys, model(), smooth, "bbaf2n");
  EXPECT_EQ(smoothed.summary.unconverged, 0);
  EXPECT_LT(smoothed.summary.median_residual_pct, 5.0);
  // Total variation of the tensions over time falls.
  auto variation = [](const FitResult& r) {
    double sum = 0;
    for (size_t k = 1; k < r.keys.size(); ++k)
      for (const auto& [name, t] : r.keys[k].tensions) sum += std::abs(t - r.keys[k - 1].tensions.at(name));
    return sum;
  };
  std::cout << "bbaf2n total variation: " << variation(plain) << " unsmoothed, " << variation(smoothed)
            << " smoothed (W = 2); median residual " << plain.summary.median_residual_pct << " -> "
            << smoothed.summary.median_residual_pct << " %\n";
  EXPECT_LT(variation(smoothed), 0.8 * variation(plain));
}

}  // namespace
}  // namespace phonoscope::fitting
