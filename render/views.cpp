// The views' cameras: perspective at a long (1 m) distance, each framing a fixed box of
// the face frame so that the framing does not jitter as the face moves; a camera offset
// (RenderOptions::camera) turns each about its box's centre and moves it nearer or
// farther with the field of view kept.
#include "render/render.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <stdexcept>

namespace phonoscope::render {
namespace {

constexpr float kDistance_mm = 1000.f;

// What a camera looks at: its direction (azimuth toward +x, elevation up), the centre of
// the framed box and the box's half width and half height across the view.
struct Framing {
  float azimuth_deg, elevation_deg;
  glm::vec3 centre;
  float half_width, half_height;
};

// The default head spans about x +-81, y -125 (neck) ..+182, z -192..+22; the mouth x +-25,
// y -10..+8 (the lower lip drops ~30 mm with the jaw fully open). The head views frame the
// head from the crown to the upper neck.
constexpr Framing kFront{0.f, 0.f, {0.f, 52.f, 0.f}, 100.f, 138.f};
constexpr Framing kSide{90.f, 0.f, {0.f, 52.f, -85.f}, 125.f, 138.f};
constexpr Framing kThreeQuarter{35.f, 8.f, {0.f, 52.f, -50.f}, 115.f, 138.f};
constexpr Framing kMouth{0.f, 0.f, {0.f, -9.f, 0.f}, 44.f, 30.f};

ViewCamera frame(const Framing& f, const CameraOffset& offset, int x, int y, int width, int height) {
  ViewCamera c;
  c.x = x, c.y = y, c.width = width, c.height = height;
  float az = glm::radians(f.azimuth_deg + offset.azimuth_deg), el = glm::radians(f.elevation_deg + offset.elevation_deg);
  glm::vec3 toEye(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  const float distance = kDistance_mm * offset.distance_scale;
  c.view = glm::lookAt(f.centre + distance * toEye, f.centre, glm::vec3(0.f, 1.f, 0.f));
  float aspect = float(width) / float(height);
  float halfHeight = std::max(f.half_height, f.half_width / aspect);
  float fovy = 2.f * std::atan(halfHeight / kDistance_mm);
  c.projection = glm::perspective(fovy, aspect, distance - 400.f, distance + 400.f);
  return c;
}

}  // namespace

std::vector<ViewCamera> viewCameras(const RenderOptions& o) {
  validate(o);
  const CameraOffset& c = o.camera;
  switch (o.view) {
    case View::Front: return {frame(kFront, c, 0, 0, o.width, o.height)};
    case View::Side: return {frame(kSide, c, 0, 0, o.width, o.height)};
    case View::ThreeQuarter: return {frame(kThreeQuarter, c, 0, 0, o.width, o.height)};
    case View::Mouth: return {frame(kMouth, c, 0, 0, o.width, o.height)};
    case View::Split: {
      int left = o.width / 2;
      return {frame(kFront, c, 0, 0, left, o.height),
              frame(kSide, c, left, 0, o.width - left, o.height)};
    }
  }
  throw std::logic_error("unhandled view");
}

glm::vec2 projectToImage(const ViewCamera& c, const glm::vec3& p) {
  glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.f);
  glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
  return {c.x + (ndc.x * 0.5f + 0.5f) * c.width, c.y + (0.5f - ndc.y * 0.5f) * c.height};
}

}  // namespace phonoscope::render
