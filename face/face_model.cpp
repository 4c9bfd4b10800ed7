#include "face/face_model.h"

#include "face/eyes.h"
#include "face/head_model.h"
#include "face/stitch.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace phonoscope::face {

namespace {

glm::vec3 toGlm(const Vec3& v) { return glm::vec3(v.x(), v.y(), v.z()); }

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

}  // namespace

FaceModel defaultFace() {
  // Built once (a tenth of a second) and copied: the bound rigging is shared, immutable.
  static const FaceModel face = [] {
    Rig rig = defaultRig();
    return FaceModel{buildHead(HeadOptions{}, rig), rig};
  }();
  return face;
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
  if (n < 2 || n > 64) throw std::runtime_error("lip_samples must be 2..64, got " + std::to_string(n));
  const std::vector<double> params = parameterVector(rig, pose);
  if (rigging.parameters != rig.parameters() ||
      rigging.lips.size() != static_cast<int>(rig.lips.control.size()))
    throw std::runtime_error("face model: the head is bound to another rig (see bindHead)");

  // Lip control points: jaw, muscles, then protrusion from the narrowing (as MouthModel).
  std::vector<Vec3> control(rigging.lips.size());
  rigging.lips.deform(params.data(), control.data());
  const double width = (control[rig.corner_l] - control[rig.corner_r]).norm();
  const double protrusion = rig.protrusion.gain * std::max(0.0, rigging.rest_width - width);
  rigging.lips.protrude(protrusion, control.data());
  LipSurface lips = rigging.tessellation(n)->evaluate(control);

  PosedFace posed;
  TriangleMesh& out = posed.mesh;
  out.positions = lips.mesh.positions;
  out.materials = lips.mesh.materials;
  out.triangles = lips.mesh.triangles;
  posed.lips = {0, unsigned(out.positions.size()), 0, out.triangles.size()};
  posed.lip_ring = lips.outer_ring;

  // Skin: the rig on the face, the lids, then its ring on the posed lip boundary.
  std::vector<glm::vec3> skin(head.skin.positions.size());
  {
    std::vector<Vec3> jaw(rigging.skin_jaw.size()), full(rigging.skin.size());
    rigging.skin_jaw.deform(params.data(), jaw.data());
    rigging.skin.deform(params.data(), full.data());
    for (size_t i = 0; i < full.size(); ++i) {
      const unsigned v = head.skin_muscled[i];
      jaw[v] += head.skin_muscle_share[v] * (full[i] - jaw[v]);
    }
    rigging.skin_jaw.protrude(protrusion, jaw.data());
    for (size_t v = 0; v < jaw.size(); ++v) skin[v] = toGlm(jaw[v]);
  }
  for (const EyeOpening& eye : head.eyes) closeLid(eye, params[rigging.blink], skin);
  // At the ring's own rate the ring is the lips' outer ring; at another, the skin's next
  // loop out is zipped to it.
  const bool sameRate = n == m;
  const unsigned skinFirst = static_cast<unsigned>(out.positions.size());
  std::vector<unsigned> remap(skin.size(), ~0u);
  std::vector<bool> skipped(skin.size(), false);
  for (size_t k = 0; k < head.mouth_ring.size(); ++k) {
    if (sameRate) remap[head.mouth_ring[k]] = lips.outer_ring[k];
    skipped[head.mouth_ring[k]] = !sameRate;
  }
  for (unsigned v = 0; v < skin.size(); ++v) {
    if (remap[v] != ~0u || skipped[v]) continue;
    remap[v] = static_cast<unsigned>(out.positions.size());
    out.positions.push_back(skin[v]);
    out.materials.push_back(head.skin.materials[v]);
  }
  posed.skin.first_vertex = skinFirst;
  posed.skin.end_vertex = static_cast<unsigned>(out.positions.size());
  posed.skin.first_triangle = out.triangles.size();
  for (size_t t = 0; t < head.skin.triangles.size(); ++t) {
    if (!sameRate && head.skin_ring_triangle[t]) continue;
    const auto& tri = head.skin.triangles[t];
    out.triangles.emplace_back(remap[tri.x], remap[tri.y], remap[tri.z]);
  }
  posed.skin.end_triangle = posed.seam.first_triangle = out.triangles.size();
  if (!sameRate) {
    glm::vec3 centre(0.f);
    for (unsigned v : lips.outer_ring) centre += out.positions[v] / float(lips.outer_ring.size());
    std::vector<unsigned> lipLoop = lips.outer_ring, band;
    for (unsigned v : head.mouth_band) band.push_back(remap[v]);
    std::vector<double> sl = anglesAround(lipLoop, out.positions, centre, 0);
    std::vector<double> sb = anglesAround(band, out.positions, centre, sl[0]);
    const bool forward = head.band_forward;
    zipLoops(band, sb, forward, lipLoop, sl, 2 * M_PI, out.triangles);
  }
  posed.seam.end_triangle = out.triangles.size();

  // Cavity: all muscles at its front, the jaw alone behind; its ring on the inner lines (or
  // at another rate, the ring behind zipped to them).
  {
    std::vector<Vec3> full(rigging.cavity.size()), jaw(rigging.cavity.size());
    rigging.cavity.deform(params.data(), full.data());
    rigging.cavity_jaw.deform(params.data(), jaw.data());
    for (size_t i = 0; i < full.size(); ++i)
      full[i] = jaw[i] + head.cavity_muscle_share[i] * (full[i] - jaw[i]);
    rigging.cavity.protrude(protrusion, full.data());
    const unsigned first = static_cast<unsigned>(out.positions.size());
    const std::vector<unsigned> inner = innerRing(lips);
    std::vector<unsigned> map(full.size(), ~0u);
    std::vector<bool> skip(full.size(), false);
    for (size_t k = 0; k < head.cavity_ring.size(); ++k) {
      if (sameRate) map[head.cavity_ring[k]] = inner[k];
      skip[head.cavity_ring[k]] = !sameRate;
    }
    for (unsigned v = 0; v < full.size(); ++v) {
      if (map[v] != ~0u || skip[v]) continue;
      map[v] = static_cast<unsigned>(out.positions.size());
      out.positions.push_back(toGlm(full[v]));
      out.materials.push_back(Material::Cavity);
    }
    posed.cavity = {first, unsigned(out.positions.size()), out.triangles.size(), 0};
    for (size_t t = sameRate ? 0 : head.cavity_front_triangles; t < head.cavity.triangles.size(); ++t) {
      const auto& tri = head.cavity.triangles[t];
      out.triangles.emplace_back(map[tri.x], map[tri.y], map[tri.z]);
    }
    posed.cavity.end_triangle = posed.cavity_seam.first_triangle = out.triangles.size();
    if (!sameRate) {
      std::vector<unsigned> band;
      for (unsigned v : head.cavity_band) band.push_back(map[v]);
      zipRings(band, m, head.cavity_band_forward, inner, n, out.triangles);
    }
    posed.cavity_seam.end_triangle = out.triangles.size();
  }

  // The eye sockets' linings behind the lid margins.
  posed.linings = {unsigned(out.positions.size()), 0, out.triangles.size(), 0};
  for (int e = 0; e < 2; ++e) {
    const EyeOpening& eye = head.eyes[e];
    for (unsigned v : eye.upper) posed.upper_margin[e].push_back(remap[v]);
    for (unsigned v : eye.lower) posed.lower_margin[e].push_back(remap[v]);
    addSocketLining(eye.centre, posed.upper_margin[e], posed.lower_margin[e], eye.forward,
                    head.eye_radius + 0.35, out);
  }
  posed.linings.end_vertex = unsigned(out.positions.size());
  posed.linings.end_triangle = out.triangles.size();

  posed.upper_teeth = appendMoved(out, head.upper_teeth, nullptr, params.data());
  posed.lower_teeth = appendMoved(out, head.lower_teeth, &rigging.lower_teeth, params.data());

  posed.brows = appendMoved(out, head.brows, &rigging.brows, params.data());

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
