// glTF morph targets named and made as ARKit's 52 blendshapes (exporters/blendshapes.h),
// so that ARKit-driven tools (Live Link Face recordings, avatar SDKs) can drive the face
// and the file's animation plays the sync as solved ARKit weights. Each shape of the
// solver's basis made from a pose is the face at that pose minus the face at its base
// (rest, or the jaw at 0.3 for mouthFunnel), the whole mesh; the shapes made on the mouth
// points (mouthClose, the lip rolls) reach the lips' and skin's vertices through Gaussian
// radial basis functions (radius 6 mm) through the points; eyeBlinkLeft/Right are the face
// at blink 1 on the face's left / right half (x > 0 / x < 0), the brow shapes their
// muscles at 1; noseSneer's geometry is inside mouthUpperUp's (the levator's whole effect),
// so its target is empty; the other shapes are empty targets.
#include "exporters/detail/gltf_bake.h"

#include "exporters/blendshapes.h"

#include <Eigen/Cholesky>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace phonoscope::exporters::detail {
namespace {

constexpr double kReach_mm = 6.0;

// The brow shapes: their muscles at 1.
const std::map<std::string, face::Pose> kBrowShapes = {
    {"browDownLeft", {{"corrugator_l", 1.0}}},
    {"browDownRight", {{"corrugator_r", 1.0}}},
    {"browInnerUp", {{"frontalis_inner_l", 1.0}, {"frontalis_inner_r", 1.0}}},
    {"browOuterUpLeft", {{"frontalis_outer_l", 1.0}}},
    {"browOuterUpRight", {{"frontalis_outer_r", 1.0}}}};

double kernel(const face::Vec3& a, const face::Vec3& b) { return std::exp(-(a - b).squaredNorm() / (kReach_mm * kReach_mm)); }

// A shape made on the mouth points, spread to the lips' and skin's vertices: the Gaussian
// interpolant through the points' displacements (least squares where points coincide).
GltfTarget pointTarget(const std::string& name, const face::TriangleMesh& rest, const std::vector<face::Vec3>& points,
                       const std::vector<face::Vec3>& displacement_mm) {
  const int n = int(points.size());
  Eigen::MatrixXd phi(n, n);
  Eigen::MatrixXd d(n, 3);
  for (int i = 0; i < n; ++i) {
    d.row(i) = displacement_mm[i].transpose();
    for (int j = 0; j < n; ++j) phi(i, j) = kernel(points[i], points[j]);
  }
  phi.diagonal().array() += 1e-6;
  const Eigen::MatrixXd c = phi.ldlt().solve(d);
  GltfTarget t{name, std::vector<glm::vec3>(rest.positions.size(), glm::vec3(0.f)),
               std::vector<glm::vec3>(rest.positions.size(), glm::vec3(0.f)), {}};
  for (std::size_t v = 0; v < rest.positions.size(); ++v) {
    if (!face::isFaceSurface(rest.materials[v])) continue;
    const face::Vec3 p(rest.positions[v].x, rest.positions[v].y, rest.positions[v].z);
    Eigen::RowVector3d delta = Eigen::RowVector3d::Zero();
    for (int j = 0; j < n; ++j) delta += kernel(p, points[j]) * c.row(j);
    if (delta.norm() < 1e-3) continue;  // under a micrometre
    t.positions[v] = glm::vec3(delta.x(), delta.y(), delta.z()) * 0.001f;
    t.moved.push_back(std::uint32_t(v));
  }
  return t;
}

// The part of a target on one side of the face (x > 0: the face's left).
GltfTarget sided(GltfTarget t, const std::string& name, const face::TriangleMesh& rest, bool left) {
  t.name = name;
  std::vector<std::uint32_t> kept;
  for (std::uint32_t v : t.moved)
    if ((rest.positions[v].x > 0) == left) kept.push_back(v);
    else t.positions[v] = t.normals[v] = glm::vec3(0.f);
  t.moved = kept;
  return t;
}

GltfTarget shapeTarget(const std::string& name, const face::Character& face, const face::TriangleMesh& rest,
                       const ArkitSolver& solver) {
  for (const ArkitShape& s : solver.basis()) {
    if (s.name != name) continue;
    if (s.pose.empty()) return pointTarget(name, rest, solver.mouthPoints({}), s.displacement_mm);
    return meshTarget(name, s.base.empty() ? rest : posedMesh(face, rest, s.base), posedMesh(face, rest, s.pose));
  }
  if (name == "eyeBlinkLeft" || name == "eyeBlinkRight")
    return sided(meshTarget(name, rest, posedMesh(face, rest, {{"blink", 1.0}})), name, rest, name == "eyeBlinkLeft");
  auto brow = kBrowShapes.find(name);
  if (brow != kBrowShapes.end()) return meshTarget(name, rest, posedMesh(face, rest, brow->second));
  return {name, std::vector<glm::vec3>(rest.positions.size(), glm::vec3(0.f)),
          std::vector<glm::vec3>(rest.positions.size(), glm::vec3(0.f)), {}};
}

}  // namespace

GltfBake arkitBake(const face::Character& face, const speechmap::FrameTracks& input, const ExportOptions& options) {
  face::TriangleMesh rest;
  GltfBake b = restBake(face, rest);
  const face::MouthModel model(face.rig);
  const ArkitSolver solver(model);
  for (std::size_t k = 0; k < arkitNames().size(); ++k) {
    b.targets.push_back(shapeTarget(arkitNames()[k], face, rest, solver));
    if (options.progress) options.progress(0.4 * (k + 1) / arkitNames().size());
  }
  for (int f = 0; f < input.frame_count; ++f) {
    const ArkitFrame frame = solver.solve(speechmap::snapshot(input, f));
    b.weights.emplace_back(frame.weights.begin(), frame.weights.end());
  }
  if (options.progress) options.progress(0.5);
  b.description = "ARKit's 52 blendshapes, weights solved per frame from the model's mouth";
  return b;
}

}  // namespace phonoscope::exporters::detail
