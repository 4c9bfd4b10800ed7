// Fromkin's vowel mouths (SPEC 8, thesis Table 4), given as bare width and height in mm,
// are reached by the fitted tensions: measured on the posed model by face::measureMouth.
#include "face/measurements.h"
#include "fitting/fit.h"

#include <gtest/gtest.h>

#include <iostream>

namespace phonoscope::fitting {
namespace {

struct Vowel {
  const char* name;
  double width_mm, height_mm;
};
const Vowel kFromkin[] = {{"a", 41, 11}, {"e", 40, 9}, {"i", 40, 8}, {"o", 24, 6}, {"u", 16, 4}};

TEST(Fromkin, BareMeasuresOfTheVowelsAreReachedWithinFivePercent) {
  const face::MouthModel model(face::defaultRig());
  keys::KeySet keys;
  keys.units = "mm";
  keys.fps = 25;
  int frame = 0;
  for (const Vowel& v : kFromkin) {
    keys.keys.push_back(keys::keyFromMeasures(frame, frame / keys.fps, v.width_mm, v.height_mm));
    frame += 10;
  }
  FitResult result = fitKeys(keys, model, FitOptions{}, "fromkin");
  EXPECT_EQ(result.mapping, Mapping::kMeasures);
  for (size_t k = 0; k < result.keys.size(); ++k) {
    const Vowel& v = kFromkin[k];
    const KeyFit& fit = result.keys[k];
    SCOPED_TRACE(std::string("/") + v.name + "/");
    EXPECT_TRUE(fit.converged) << fit.problem;
    face::MouthMeasures reached = face::measureMouth(model, fit.tensions);
    std::cout << "/" << v.name << "/ " << v.width_mm << " x " << v.height_mm << " mm: reached "
              << reached.width_mm << " x " << reached.height_mm << " mm (protrusion " << reached.protrusion_mm
              << " mm), jaw " << fit.tensions.at("jaw") << " orbicularis " << fit.tensions.at("orbicularis_oris")
              << "\n";
    EXPECT_NEAR(reached.width_mm, v.width_mm, 0.05 * v.width_mm);
    EXPECT_NEAR(reached.height_mm, v.height_mm, 0.05 * v.height_mm);
    EXPECT_LT(fit.residual_pct, 5.0);
  }
  // Rounded vowels pout: protrusion follows the narrowing (thesis 5.9).
  EXPECT_GT(face::measureMouth(model, result.keys[4].tensions).protrusion_mm,
            face::measureMouth(model, result.keys[0].tensions).protrusion_mm + 1.0);
}

}  // namespace
}  // namespace phonoscope::fitting
