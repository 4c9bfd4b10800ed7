// Importer for dlib's 68-point face layout (iBUG 300-W markup).
#include "keys/keys.h"

#include <stdexcept>

namespace phonoscope::keys {

std::string dlib68PointName(int index) {
  if (index < 0 || index > 67)
    throw std::runtime_error("dlib 68-point index " + std::to_string(index) + " is outside 0..67");
  if (index >= 60) return "inner_" + std::to_string(index - 60);
  if (index >= 48) return "outer_" + std::to_string(index - 48);
  if (index >= 36) return "ref_eye_" + std::to_string(index - 36);
  if (index >= 27) return "ref_nose_" + std::to_string(index - 27);
  if (index == 8) return "jaw";
  return "";  // jaw line and brows move with speech and expression
}

MouthKey keyFromDlib68(int frame, double time_s, const std::map<int, Eigen::Vector2d>& points) {
  MouthKey key;
  key.frame = frame;
  key.time_s = time_s;
  for (const auto& [index, p] : points) {
    std::string name = dlib68PointName(index);
    if (name.empty()) continue;
    (name.rfind("ref_", 0) == 0 ? key.reference : key.points)[name] = p;
  }
  deriveAliases(key);
  return key;
}

}  // namespace phonoscope::keys
