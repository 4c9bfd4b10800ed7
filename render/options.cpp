// Render options: view names, validation, and the text forms the command line uses.
#include "render/render.h"

#include "common/text.h"

#include <cstdio>
#include <stdexcept>

namespace phonoscope::render {

const std::vector<std::string>& viewNames() {
  static const std::vector<std::string> names{"front", "side", "three-quarter", "split", "mouth"};
  return names;
}

const char* viewName(View view) { return viewNames()[static_cast<int>(view)].c_str(); }

View parseView(const std::string& name) {
  const auto& names = viewNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<View>(i);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown view '" + name + "' (views: " + list + ")");
}

void validate(const RenderOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > kMaxRenderSide || o.height > kMaxRenderSide)
    throw std::runtime_error("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " must be 1.." +
                             std::to_string(kMaxRenderSide) + " on each side");
  if (o.view == View::Split && o.width < 2)
    throw std::runtime_error("the split view needs an image at least 2 pixels wide");
  if (o.samples != 1 && o.samples != 2 && o.samples != 4 && o.samples != 8)
    throw std::runtime_error("multisample count " + std::to_string(o.samples) +
                             " must be 1, 2, 4 or 8");
  if (o.threads < 1 || o.threads > 8)
    throw std::runtime_error("render threads " + std::to_string(o.threads) + " must be 1..8");
  for (int i = 0; i < 3; ++i)
    if (!(o.background[i] >= 0.f && o.background[i] <= 1.f))
      throw std::runtime_error("background colour components must be in 0..1");
  for (const glm::vec3& c : o.palette)
    for (int i = 0; i < 3; ++i)
      if (!(c[i] >= 0.f && c[i] <= 1.f)) throw std::runtime_error("material colour components must be in 0..1");
  validate(o.camera);
  validate(o.light);
}

namespace {

bool within(float value, float low, float high) { return value >= low && value <= high; }

}  // namespace

void validate(const CameraOffset& c) {
  if (!within(c.azimuth_deg, -30, 30) || !within(c.elevation_deg, -30, 30) || !within(c.distance_scale, 0.5f, 2))
    throw std::runtime_error("camera offset: turns must be within +-30 degrees and the distance scale 0.5..2");
}

void validate(const Lighting& l) {
  bool ok = within(l.azimuth_deg, -60, 60) && within(l.elevation_deg, -60, 60);
  for (int i = 0; i < 3; ++i) ok = ok && within(l.tint[i], 0, 2);
  if (!ok) throw std::runtime_error("lighting: turns must be within +-60 degrees and the tint 0..2");
}

Shading parseShading(const std::string& name) {
  if (name == "phong") return Shading::Phong;
  if (name == "gouraud") return Shading::Gouraud;
  throw std::runtime_error("unknown shading '" + name + "' (phong, gouraud)");
}

glm::ivec2 parseSize(const std::string& text, const std::string& where) {
  const common::Size size = common::parseSize(text, where, kMaxRenderSide);
  return {size.width, size.height};
}

glm::vec3 parseColour(const std::string& text) {
  unsigned r = 0, g = 0, b = 0;
  int used = 0;
  if (text.size() == 7 && std::sscanf(text.c_str(), "#%2x%2x%2x%n", &r, &g, &b, &used) == 3 && used == 7)
    return glm::vec3(r, g, b) / 255.f;
  float c[3];
  if (std::sscanf(text.c_str(), "%f,%f,%f%n", &c[0], &c[1], &c[2], &used) == 3 && used == int(text.size()) &&
      c[0] >= 0 && c[0] <= 1 && c[1] >= 0 && c[1] <= 1 && c[2] >= 0 && c[2] <= 1)
    return {c[0], c[1], c[2]};
  throw std::runtime_error("colour '" + text + "' is not #RRGGBB or R,G,B in 0..1");
}

}  // namespace phonoscope::render
