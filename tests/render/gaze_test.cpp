// The eyes look at the camera: in every view, under the variation's camera offsets and
// head motion, the pupil (a dark disc, the iris' centre) is centred within 1 px where the
// eyeball's centre projects, as an eye looking into the lens shows it; the iris spans
// about the same point across (within 2 px).
// Pupil and iris are drawn in flat label colours (green, blue) to find them.
#include "face/face_model.h"
#include "render/render.h"
#include "render/variation.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace phonoscope;
using namespace phonoscope::render;

namespace {

bool isPupil(const std::uint8_t* p) { return p[1] > 60 && p[1] > 2 * p[0] && p[1] > 2 * p[2]; }
bool isIris(const std::uint8_t* p) { return p[2] > 60 && p[2] > 2 * p[0] && p[2] > 2 * p[1]; }

struct EyeInImage {
  glm::vec2 pupil;     // centroid of the pupil's pixels
  float iris_mid = 0;  // midpoint of the iris and pupil across the pupil's row
  int pupil_pixels = 0;
};

// Eye seen near `at` (within 14 px).
EyeInImage findEye(const Image& im, glm::vec2 at) {
  EyeInImage eye;
  glm::vec2 sum(0.f);
  const int r = 14;
  for (int y = int(at.y) - r; y <= int(at.y) + r; ++y)
    for (int x = int(at.x) - r; x <= int(at.x) + r; ++x)
      if (isPupil(im.pixel(x, y))) sum += glm::vec2(x + 0.5f, y + 0.5f), ++eye.pupil_pixels;
  if (eye.pupil_pixels == 0) return eye;
  eye.pupil = sum / float(eye.pupil_pixels);
  const int row = int(eye.pupil.y);
  int left = 1 << 30, right = -1;  // the outermost iris pixels across the row (highlights inside)
  for (int x = int(at.x) - 2 * r; x <= int(at.x) + 2 * r; ++x)
    if (isIris(im.pixel(x, row)) || isPupil(im.pixel(x, row))) left = std::min(left, x), right = std::max(right, x);
  eye.iris_mid = 0.5f * (left + right + 1);
  return eye;
}

// Renders the rest face seen with `options` and moved by `motion`, its eyes on `focus`,
// and returns the larger miss of a pupil (and half of an iris' across) from its eyeball
// centre's projection.
float worstMiss(RenderOptions options, const glm::mat4& motion, const glm::vec3& focus) {
  options.palette[int(face::Material::Pupil)] = {0.f, 0.9f, 0.f};
  options.palette[int(face::Material::Iris)] = {0.f, 0.f, 0.9f};
  face::PoseOptions pose;
  pose.focus = focus;
  face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), {}, pose);
  moveHead(mesh, motion);
  const Image im = Renderer(options).render(mesh);
  const ViewCamera camera = viewCameras(options).front();
  float worst = 0;
  for (const Eigen::Vector3d& c : test::defaultModel().head.eyes.centres) {
    const glm::vec3 centre = glm::vec3(motion * glm::vec4(c.x(), c.y(), c.z(), 1.f));
    // The far eye of a profile is behind the nose: seen are eyes whose gaze toward the
    // camera leans outward on their own side rather than across the face.
    const glm::vec3 gaze = glm::normalize(focus - glm::vec3(c.x(), c.y(), c.z()));
    if (glm::dot(gaze, glm::vec3(c.x() > 0 ? 0.5f : -0.5f, 0.f, 1.f)) < 0) continue;
    const glm::vec2 at = projectToImage(camera, centre);
    const EyeInImage eye = findEye(im, at);
    EXPECT_GT(eye.pupil_pixels, 12) << "a pupil near " << at.x << ", " << at.y;
    if (eye.pupil_pixels == 0) return 1e9f;
    // The lid corners and the nose clip the iris' sides in an oblique view: its extent
    // across counts half (a 1 px miss allows 2 px there) against the pupil's centre.
    worst = std::max({worst, glm::length(eye.pupil - at), 0.5f * std::abs(eye.iris_mid - at.x)});
  }
  return worst;
}

}  // namespace

// The side view's camera is beyond the eyes' reach (EyeballOptions::max_turn_deg): they
// look toward it askance.
TEST(Gaze, TheEyesLookAtTheCameraInEveryView) {
  for (View view : {View::Front, View::ThreeQuarter}) {
    RenderOptions o;
    o.view = view;
    EXPECT_LT(worstMiss(o, glm::mat4(1.f), gazeTarget(o)), 1.f) << viewName(view);
  }
  // Eyes looking ahead (at the front camera) are off centre in the three-quarter view.
  RenderOptions o;
  o.view = View::ThreeQuarter;
  EXPECT_GT(worstMiss(o, glm::mat4(1.f), face::PoseOptions{}.focus), 4.f);
}

TEST(Gaze, TheEyesFollowTheCameraAsTheHeadMoves) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Variation v = variationFromSeed(seed);
    RenderOptions o;
    o.view = seed == 2 ? View::ThreeQuarter : View::Front;
    applyVariation(v, o);
    for (double t : {0.4, 1.7}) {
      const glm::mat4 motion = headMotionAt(v, t);
      EXPECT_LT(worstMiss(o, motion, gazeTarget(o, motion)), 1.f) << "seed " << seed << " at " << t << " s";
    }
  }
}
