// Oculus (Meta) Lipsync viseme weights from the measured mouth and the viseme hint
// (exporters/blendshapes.h).
#include "exporters/blendshapes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::exporters {
namespace {

// The viseme table class each viseme stands for, in ovrVisemeNames() order.
const std::array<const char*, kVisemeCount> kClasses = {"rest", "closed", "fv", "th", "teeth", "back", "sh", "teeth",
                                                        "l", "r", "open", "open_mid", "spread", "round_open", "rounded"};

constexpr double kOpeningStep_mm = 1.5, kWidthStep = 0.05, kProtrusionStep_mm = 1.0;  // width: of the rest width
constexpr double kUnhinted = 0.02;  // the weight kept by visemes a hint does not name

}  // namespace

const std::vector<std::string>& ovrVisemeNames() {
  static const std::vector<std::string> names = {"sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS",
                                                 "nn",  "RR", "aa", "E",  "ih", "oh", "ou"};
  return names;
}

VisemeWeigher::VisemeWeigher(const face::MouthModel& model, const speechmap::VisemeTable& table)
    : table_(table), rest_width_(model.restWidth()) {
  for (int v = 0; v < kVisemeCount; ++v) {
    if (!table.classes.count(kClasses[v]))
      throw std::runtime_error(std::string("viseme table: no class '") + kClasses[v] + "' for the viseme " +
                               ovrVisemeNames()[v]);
    prototypes_[v] = face::measureMouth(model, table.preset(kClasses[v]));
  }
}

std::array<double, kVisemeCount> VisemeWeigher::weigh(const face::MouthMeasures& mouth, const std::string& hint) const {
  std::string hinted;
  if (!hint.empty()) {
    hinted = table_.classOf(hint);
    if (hinted.empty()) throw std::runtime_error("viseme label '" + hint + "' is not a known phone or viseme class");
  }
  std::array<double, kVisemeCount> w{};  // log weights first: a far mouth does not underflow
  for (int v = 0; v < kVisemeCount; ++v) {
    const face::MouthMeasures& p = prototypes_[v];
    const double dh = (mouth.height_mm - p.height_mm) / kOpeningStep_mm;
    const double dw = (mouth.width_mm - p.width_mm) / (kWidthStep * rest_width_);
    const double dp = (mouth.protrusion_mm - p.protrusion_mm) / kProtrusionStep_mm;
    w[v] = -0.5 * (dh * dh + dw * dw + dp * dp) + (hinted.empty() || hinted == kClasses[v] ? 0.0 : std::log(kUnhinted));
  }
  const double top = *std::max_element(w.begin(), w.end());
  double sum = 0;
  for (double& x : w) sum += (x = std::exp(x - top));
  for (double& x : w) x /= sum;
  return w;
}

}  // namespace phonoscope::exporters
