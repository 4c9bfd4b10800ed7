#include "face/face_model.h"

#include "face/eyes.h"
#include "face/head_model.h"
#include "face/stitch.h"

#include <stdexcept>

namespace phonoscope::face {

namespace {

glm::vec3 toGlm(const Vec3& v) { return glm::vec3(v.x(), v.y(), v.z()); }

Vec3 blendOf(const std::vector<std::pair<int, double>>& blend, const std::vector<Vec3>& control) {
  Vec3 p = Vec3::Zero();
  for (auto [index, w] : blend) p += w * control[index];
  return p;
}

// Appends `rest` moved by a deformer (or as it is) and its triangles; returns the part.
PosedFace::Part appendMoved(TriangleMesh& out, const TriangleMesh& rest, const Deformer* deformer,
                            const double* params) {
  PosedFace::Part part;
  part.first_vertex = static_cast<unsigned>(out.positions.size());
  part.first_triangle = out.triangles.size();
  if (deformer) {
    std::vector<Vec3> moved(deformer->size());
    deformer->deform(params, moved.data());
    for (const Vec3& p : moved) out.positions.push_back(toGlm(p));
  } else {
    out.positions.insert(out.positions.end(), rest.positions.begin(), rest.positions.end());
  }
  out.materials.insert(out.materials.end(), rest.materials.begin(), rest.materials.end());
  for (const auto& t : rest.triangles) out.triangles.push_back(t + glm::uvec3(part.first_vertex));
  part.end_vertex = static_cast<unsigned>(out.positions.size());
  part.end_triangle = out.triangles.size();
  return part;
}

// Output indices of a ring sampled at m per patch side where it meets a lip loop sampled
// at n: the lip's vertex where the ring positions coincide, otherwise a new vertex on the
// posed lip curve (`onCurve`, the sample's blend of control points).
std::vector<unsigned> ringVertices(const std::vector<unsigned>& lipLoop, int n, int m,
                                   const std::vector<std::vector<std::pair<int, double>>>& blends,
                                   const std::vector<Vec3>& control, Material material,
                                   TriangleMesh& out) {
  std::vector<unsigned> ring;
  const int count = 4 * (m - 1);
  for (int k = 0; k < count; ++k) {
    if ((k * (n - 1)) % (m - 1) == 0) {
      ring.push_back(lipLoop[k * (n - 1) / (m - 1)]);
      continue;
    }
    ring.push_back(static_cast<unsigned>(out.positions.size()));
    out.positions.push_back(toGlm(blendOf(blends[k], control)));
    out.materials.push_back(material);
  }
  return ring;
}

}  // namespace

FaceModel defaultFace() {
  Rig rig = defaultRig();
  return {buildHead(HeadOptions{}, rig), rig};
}

TriangleMesh poseMesh(const FaceModel& face, const Pose& pose, const PoseOptions& options) {
  return poseFace(face, pose, options).mesh;
}

PosedFace poseFace(const FaceModel& face, const Pose& pose, const PoseOptions& options) {
  const Rig& rig = face.rig;
  const Head& head = face.head;
  if (!head.rigging) throw std::runtime_error("face model: the head is not bound to a rig");
  const HeadRigging& rigging = *head.rigging;
  const int n = options.lip_samples, m = head.ring_samples;
  if (n < 2) throw std::runtime_error("lip_samples must be at least 2");
  const std::vector<double> params = parameterVector(rig, pose);

  // Lip control points: jaw, muscles, then protrusion from the narrowing (as MouthModel).
  std::vector<Vec3> control(rigging.lips.size());
  rigging.lips.deform(params.data(), control.data());
  const double width = (control[rig.corner_l] - control[rig.corner_r]).norm();
  const double protrusion = rig.protrusion.gain * std::max(0.0, rigging.rest_width - width);
  rigging.lips.protrude(protrusion, control.data());
  LipSurface lips = n == rigging.tessellation.samples()
                        ? rigging.tessellation.evaluate(control)
                        : LipTessellation(rig.lips, n).evaluate(control);

  PosedFace posed;
  TriangleMesh& out = posed.mesh;
  out.positions = lips.mesh.positions;
  out.materials = lips.mesh.materials;
  out.triangles = lips.mesh.triangles;
  posed.lips = {0, unsigned(out.positions.size()), 0, out.triangles.size()};

  // Skin: the rig on the face, the lids, then its ring on the posed lip boundary.
  std::vector<glm::vec3> skin = head.skin.positions;
  {
    std::vector<Vec3> moved(rigging.skin.size());
    rigging.skin.deform(params.data(), moved.data());
    rigging.skin.protrude(protrusion, moved.data());
    for (size_t i = 0; i < moved.size(); ++i) skin[head.skin_movable[i]] = toGlm(moved[i]);
  }
  for (const EyeOpening& eye : head.eyes) closeLid(eye, params[rigging.blink], skin);
  const unsigned skinFirst = static_cast<unsigned>(out.positions.size());
  std::vector<unsigned> ring =
      ringVertices(lips.outer_ring, n, m, rigging.outer_blend, control, Material::Lip, out);
  std::vector<unsigned> remap(skin.size(), ~0u);
  for (size_t k = 0; k < ring.size(); ++k) remap[head.mouth_ring[k]] = ring[k];
  for (unsigned v = 0; v < skin.size(); ++v) {
    if (remap[v] != ~0u) continue;
    remap[v] = static_cast<unsigned>(out.positions.size());
    out.positions.push_back(skin[v]);
    out.materials.push_back(head.skin.materials[v]);
  }
  posed.skin.first_vertex = skinFirst;
  posed.skin.end_vertex = static_cast<unsigned>(out.positions.size());
  posed.skin.first_triangle = out.triangles.size();
  for (const auto& t : head.skin.triangles) out.triangles.emplace_back(remap[t.x], remap[t.y], remap[t.z]);
  posed.skin.end_triangle = posed.seam.first_triangle = out.triangles.size();
  zipRings(ring, m, head.ring_forward, lips.outer_ring, n, out.triangles);
  posed.seam.end_triangle = out.triangles.size();

  // Cavity: all muscles at its front, the jaw alone behind; its ring on the inner lines.
  {
    std::vector<Vec3> full(rigging.cavity.size()), jaw(rigging.cavity.size());
    rigging.cavity.deform(params.data(), full.data());
    rigging.cavity_jaw.deform(params.data(), jaw.data());
    for (size_t i = 0; i < full.size(); ++i)
      full[i] = jaw[i] + head.cavity_muscle_share[i] * (full[i] - jaw[i]);
    rigging.cavity.protrude(protrusion, full.data());
    const unsigned first = static_cast<unsigned>(out.positions.size());
    std::vector<unsigned> inner = innerRing(lips);
    std::vector<unsigned> front =
        ringVertices(inner, n, m, rigging.inner_blend, control, Material::Cavity, out);
    std::vector<unsigned> map(full.size(), ~0u);
    for (size_t k = 0; k < front.size(); ++k) map[head.cavity_ring[k]] = front[k];
    for (unsigned v = 0; v < full.size(); ++v) {
      if (map[v] != ~0u) continue;
      map[v] = static_cast<unsigned>(out.positions.size());
      out.positions.push_back(toGlm(full[v]));
      out.materials.push_back(Material::Cavity);
    }
    posed.cavity = {first, unsigned(out.positions.size()), out.triangles.size(), 0};
    for (const auto& t : head.cavity.triangles) out.triangles.emplace_back(map[t.x], map[t.y], map[t.z]);
    posed.cavity.end_triangle = posed.cavity_seam.first_triangle = out.triangles.size();
    zipRings(front, m, head.cavity_ring_forward, inner, n, out.triangles);
    posed.cavity_seam.end_triangle = out.triangles.size();
  }

  // The eye sockets' linings behind the lid margins.
  posed.linings = {unsigned(out.positions.size()), 0, out.triangles.size(), 0};
  for (int e = 0; e < 2; ++e) {
    const EyeOpening& eye = head.eyes[e];
    for (unsigned v : eye.upper) posed.upper_margin[e].push_back(remap[v]);
    for (unsigned v : eye.lower) posed.lower_margin[e].push_back(remap[v]);
    addSocketLining(eye.centre, posed.upper_margin[e], posed.lower_margin[e],
                    head.eye_radius + 0.35, out);
  }
  posed.linings.end_vertex = unsigned(out.positions.size());
  posed.linings.end_triangle = out.triangles.size();

  posed.upper_teeth = appendMoved(out, head.upper_teeth, nullptr, params.data());
  posed.lower_teeth = appendMoved(out, head.lower_teeth, &rigging.lower_teeth, params.data());

  posed.eyeballs = {unsigned(out.positions.size()), 0, out.triangles.size(), 0};
  const Vec3 focus(options.focus.x, options.focus.y, options.focus.z);
  for (int e = 0; e < 2; ++e) {
    posed.pupil[e] = static_cast<unsigned>(out.positions.size());
    EyeballOptions eyeOptions;
    eyeOptions.radius = head.eye_radius;
    append(out, eyeball(head.eyes[e].centre, focus, params[rigging.pupil], eyeOptions));
  }
  posed.eyeballs.end_vertex = unsigned(out.positions.size());
  posed.eyeballs.end_triangle = out.triangles.size();
  computeNormals(out);
  return posed;
}

}  // namespace phonoscope::face
