// Importer for Brooke & Summerfield's 12 articulatory points and 3 reference marks
// (thesis 5.5.2), marked on one side of the mouth.
#include "keys/keys.h"

#include <array>
#include <stdexcept>

namespace phonoscope::keys {

std::string brookeSummerfieldPointName(int number, Side side) {
  // Numbers 1..12 on the subject's right; centre points are the same on both sides.
  static const std::array<const char*, 12> right = {
      "jaw",     "outer_3", "outer_2", "outer_1",              "outer_0", "outer_9",
      "outer_10", "outer_lower_corner_r", "inner_2", "inner_6", "inner_0", "inner_lower_corner_r"};
  static const std::array<const char*, 12> left = {
      "jaw",    "outer_3", "outer_4", "outer_5",              "outer_6", "outer_9",
      "outer_8", "outer_lower_corner_l", "inner_2", "inner_6", "inner_4", "inner_lower_corner_l"};
  if (number < 1 || number > 12)
    throw std::runtime_error("Brooke & Summerfield point " + std::to_string(number) + " is outside 1..12");
  return (side == Side::kRight ? right : left)[number - 1];
}

std::string brookeSummerfieldReferenceName(const std::string& mark, Side side) {
  if (mark == "nose") return "ref_nose";
  if (mark != "temple" && mark != "cheek")
    throw std::runtime_error("Brooke & Summerfield reference mark '" + mark +
                             "' is not nose, temple or cheek");
  return "ref_" + mark + (side == Side::kRight ? "_r" : "_l");
}

MouthKey keyFromBrookeSummerfield(int frame, double time_s,
                                  const std::map<int, Eigen::Vector2d>& points,
                                  const std::map<std::string, Eigen::Vector2d>& marks, Side side) {
  MouthKey key;
  key.frame = frame;
  key.time_s = time_s;
  for (const auto& [number, p] : points) key.points[brookeSummerfieldPointName(number, side)] = p;
  for (const auto& [mark, p] : marks) key.reference[brookeSummerfieldReferenceName(mark, side)] = p;
  deriveAliases(key);
  return key;
}

}  // namespace phonoscope::keys
