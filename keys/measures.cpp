// Bare mouth measures (Fromkin's width and height) and the same measures taken from points.
#include "keys/keys.h"

namespace phonoscope::keys {

MouthKey keyFromMeasures(int frame, double time_s, double width, double height) {
  MouthKey key;
  key.frame = frame;
  key.time_s = time_s;
  key.width = width;
  key.height = height;
  return key;
}

namespace {

const Eigen::Vector2d* find(const MouthKey& key, const std::string& name) {
  auto it = key.points.find(name);
  if (it != key.points.end()) return &it->second;
  for (const auto& [alias, canonical] : pointAliases()) {
    if (name == canonical) return find(key, alias);
  }
  return nullptr;
}

}  // namespace

std::optional<double> mouthWidth(const MouthKey& key) {
  if (key.width) return key.width;
  const Eigen::Vector2d *r = find(key, "outer_0"), *l = find(key, "outer_6");
  if (!r || !l) return std::nullopt;
  return (*l - *r).norm();
}

std::optional<double> innerOpening(const MouthKey& key) {
  if (key.height) return key.height;
  // Down across the corner axis (image y grows downward): the outer corners, else the
  // inner corners, else the image vertical.
  Eigen::Vector2d down(0, 1);
  const Eigen::Vector2d *r = find(key, "outer_0"), *l = find(key, "outer_6");
  if (!r || !l) r = find(key, "inner_0"), l = find(key, "inner_4");
  if (r && l && (*l - *r).norm() > 0) {
    Eigen::Vector2d axis = (*l - *r).normalized();
    down = {-axis.y(), axis.x()};
  }
  double sum = 0;
  int pairs = 0;
  for (auto [upper, lower] : {std::pair{"inner_1", "inner_7"}, std::pair{"inner_2", "inner_6"},
                              std::pair{"inner_3", "inner_5"}}) {
    const Eigen::Vector2d *u = find(key, upper), *d = find(key, lower);
    if (!u || !d) continue;
    sum += (*d - *u).dot(down);
    ++pairs;
  }
  if (pairs == 0) return std::nullopt;
  return sum / pairs;
}

}  // namespace phonoscope::keys
