// Variations drawn from seeds (render/variation.h).
#include "render/variation.h"

#include "face/identity.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace phonoscope::render {
namespace {

constexpr std::uint64_t kStream = 0x5bd1e9955bd1e995ull;
constexpr std::array<float, 6> kSwayLimit{2.5f, 2.f, 1.2f, 2.f, 1.5f, 2.f};  // deg, deg, deg, mm, mm, mm
constexpr float kSecondSine = 0.35f;
const glm::vec3 kPivot{0.f, -70.f, -80.f};
constexpr float kCollar_y = -95.f, kUnderJaw_y = -60.f;  // moveHead's blend along the neck
constexpr double kTwoPi = 6.283185307179586;

float between(std::mt19937_64& rng, double low, double high) { return float(low + (high - low) * face::unitDraw(rng)); }

Sway drawSway(std::mt19937_64& rng, float limit) {
  Sway s;
  s.amplitude = limit * between(rng, 0.5, 1.0);
  s.frequency_hz = {between(rng, 0.15, 0.35), between(rng, 0.5, 0.9)};
  s.phase = {between(rng, 0, kTwoPi), between(rng, 0, kTwoPi)};
  return s;
}

float swayAt(const Sway& s, double t) {
  return float(s.amplitude * (std::sin(kTwoPi * s.frequency_hz[0] * t + s.phase[0]) +
                              kSecondSine * std::sin(kTwoPi * s.frequency_hz[1] * t + s.phase[1])));
}

// The generator of the blink gaps: a stream of its own after the variation's draws.
std::mt19937_64 blinkStream(const Variation& v) { return std::mt19937_64((v.seed ^ kStream) + 1); }

}  // namespace

Variation variationFromSeed(std::uint64_t seed) {
  if (seed > face::kMaxSeed)
    throw std::runtime_error("variation " + std::to_string(seed) + " is past the largest seed, " +
                             std::to_string(face::kMaxSeed));
  Variation v;
  v.seed = seed;
  if (seed == 0) return v;
  std::mt19937_64 rng(seed ^ kStream);
  v.light.azimuth_deg = between(rng, -25, 25);
  v.light.elevation_deg = between(rng, -15, 15);
  const float warmth = between(rng, -1, 1), intensity = between(rng, 0.9, 1.1);
  v.light.tint = intensity * glm::vec3(1.f + 0.06f * warmth, 1.f, 1.f - 0.10f * warmth);
  v.camera.azimuth_deg = between(rng, -6, 6);
  v.camera.elevation_deg = between(rng, -4, 4);
  v.camera.distance_scale = between(rng, 0.94, 1.08);
  for (int axis = 0; axis < 6; ++axis) v.head[axis] = drawSway(rng, kSwayLimit[axis]);
  v.blinks_per_minute = between(rng, 14, 20);
  v.blink_s = between(rng, 0.10, 0.15);
  return v;
}

void applyVariation(const Variation& v, RenderOptions& options) {
  options.camera = v.camera;
  options.light = v.light;
}

glm::mat4 headMotionAt(const Variation& v, double t) {
  if (v.seed == 0) return glm::mat4(1.f);
  glm::mat4 m = glm::translate(glm::mat4(1.f), glm::vec3(swayAt(v.head[3], t), swayAt(v.head[4], t), swayAt(v.head[5], t)));
  m = glm::translate(m, kPivot);
  m = glm::rotate(m, glm::radians(swayAt(v.head[0], t)), {0.f, 1.f, 0.f});
  m = glm::rotate(m, glm::radians(swayAt(v.head[1], t)), {1.f, 0.f, 0.f});
  m = glm::rotate(m, glm::radians(swayAt(v.head[2], t)), {0.f, 0.f, 1.f});
  return glm::translate(m, -kPivot);
}

glm::vec3 gazeTarget(const RenderOptions& options, const glm::mat4& motion) {
  const glm::vec4 camera = glm::inverse(viewCameras(options).front().view) * glm::vec4(0.f, 0.f, 0.f, 1.f);
  return glm::vec3(glm::inverse(motion) * camera);
}

void moveHead(face::TriangleMesh& mesh, const glm::mat4& motion) {
  const glm::mat3 turn(motion);
  const bool normals = mesh.normals.size() == mesh.positions.size();
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    glm::vec3& p = mesh.positions[i];
    const float w = glm::smoothstep(kCollar_y, kUnderJaw_y, p.y);
    if (w == 0.f) continue;
    if (normals) mesh.normals[i] = glm::normalize(glm::mix(mesh.normals[i], turn * mesh.normals[i], w));
    p = glm::mix(p, glm::vec3(motion * glm::vec4(p, 1.f)), w);
  }
}

std::vector<double> blinkStarts(const Variation& v, double duration_s) {
  std::vector<double> starts;
  if (v.seed == 0 || v.blinks_per_minute <= 0) return starts;
  const double gap = 60.0 / v.blinks_per_minute;
  std::mt19937_64 rng = blinkStream(v);
  for (double t = gap * (0.5 + face::unitDraw(rng)); t < duration_s; t += gap * (0.5 + face::unitDraw(rng)))
    starts.push_back(t);
  return starts;
}

double blinkAt(const Variation& v, const std::vector<double>& starts, double t) {
  auto after = std::upper_bound(starts.begin(), starts.end(), t);  // the blink under way started before
  if (after == starts.begin()) return 0;
  const double u = (t - *(after - 1)) / v.blink_s;
  if (u >= 1) return 0;
  constexpr double kClosing = 1.0 / 3.0;
  return u < kClosing ? std::sin(0.5 * M_PI * u / kClosing) : std::cos(0.5 * M_PI * (u - kClosing) / (1 - kClosing));
}

nlohmann::json variationJson(const Variation& v) {
  const auto r = [](double x) { return std::round(x * 1e4) / 1e4; };
  nlohmann::json head = nlohmann::json::array();
  for (const Sway& s : v.head)
    head.push_back({{"amplitude", r(s.amplitude)},
                    {"frequency_hz", {r(s.frequency_hz[0]), r(s.frequency_hz[1])}},
                    {"phase", {r(s.phase[0]), r(s.phase[1])}}});
  return {{"seed", v.seed},
          {"camera", {{"azimuth_deg", r(v.camera.azimuth_deg)}, {"elevation_deg", r(v.camera.elevation_deg)},
                      {"distance_scale", r(v.camera.distance_scale)}}},
          {"light", {{"azimuth_deg", r(v.light.azimuth_deg)}, {"elevation_deg", r(v.light.elevation_deg)},
                     {"tint", {r(v.light.tint.r), r(v.light.tint.g), r(v.light.tint.b)}}}},
          {"head", head},
          {"blinks_per_minute", r(v.blinks_per_minute)},
          {"blink_s", r(v.blink_s)}};
}

}  // namespace phonoscope::render
