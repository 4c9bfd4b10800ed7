// The fit file: what fitKeys found, as JSON that the speech map reads back.
#include "fitting/fit.h"
#include "speechmap/fitted.h"
#include "synthetic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace phonoscope::fitting {
namespace {

FitResult smallFit(FitOptions options = {}) {
  const face::MouthModel model(face::defaultRig());
  std::mt19937 rng(12);
  keys::KeySet keys = synthetic::keySet(model, {{{"jaw", 0.3}}, {{"orbicularis_oris", 0.4}, {"jaw", 0.1}}},
                                  synthetic::KeyOptions{}, rng);
  return fitKeys(keys, model, options, "keys.json");
}

TEST(FitJson, HoldsTheFieldsOfEveryKeyAndTheSummary) {
  const FitResult fit = smallFit();
  nlohmann::json j = nlohmann::json::parse(fitJsonText(fit));
  EXPECT_EQ(j["format"], "phonoscope-fit");
  EXPECT_EQ(j["mapping"], "landmarks");
  ASSERT_EQ(j["keys"].size(), 2u);
  const auto& k = j["keys"][1];
  EXPECT_EQ(k["frame"], 5);
  EXPECT_DOUBLE_EQ(k["time_s"].get<double>(), 0.2);
  EXPECT_EQ(k["tensions"].size(), 8u);
  EXPECT_NEAR(k["tensions"]["orbicularis_oris"].get<double>(), fit.keys[1].tensions.at("orbicularis_oris"), 1e-5);
  EXPECT_TRUE(k["converged"].get<bool>());
  EXPECT_FALSE(k.contains("problem"));
  EXPECT_NEAR(k["residual_pct"].get<double>(), 100 * k["residual_mm"].get<double>() / 50, 1e-3);
  EXPECT_NEAR(j["summary"]["worst_residual_pct"].get<double>(), fit.summary.worst_residual_pct, 1e-4);
  EXPECT_EQ(j["summary"]["keys"], 2);
}

TEST(FitJson, AnUnconvergedKeySaysWhy) {
  FitOptions options;
  options.max_iterations = 1;
  auto j = fitToJson(smallFit(options));
  bool reported = false;
  for (const auto& k : j["keys"])
    if (!k["converged"].get<bool>()) reported = k["problem"] == "no convergence in 1 iterations";
  EXPECT_TRUE(reported);
  EXPECT_GT(j["summary"]["unconverged"].get<int>(), 0);
}

TEST(FitJson, TheSpeechMapReadsIt) {
  const FitResult fit = smallFit();
  auto keys = speechmap::parseFittedKeys(fitJsonText(fit), "fit.json");
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1].frame, 5);
  EXPECT_NEAR(keys[1].tensions.at("jaw"), fit.keys[1].tensions.at("jaw"), 1e-5);
  EXPECT_NEAR(speechmap::fittedKeysFps(keys), 25, 1e-6);
}

}  // namespace
}  // namespace phonoscope::fitting
