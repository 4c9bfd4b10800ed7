#include "face/face_model.h"

#include "face/detail/head_shape.h"
#include "face/detail/rigging.h"
#include "face/detail/stitch.h"
#include "face/eyes.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace phonoscope::face {

namespace {

glm::vec3 toGlm(const Vec3& v) { return glm::vec3(v.x(), v.y(), v.z()); }

std::vector<glm::vec3> toGlm(const std::vector<Vec3>& points) {
  std::vector<glm::vec3> out;
  out.reserve(points.size());
  for (const Vec3& p : points) out.push_back(toGlm(p));
  return out;
}

// What each part's step reads: the head and its rigging, the tensions (in
// rig.parameters() order) and the posed lips with their protrusion.
struct Posing {
  const Head& head;
  const HeadRigging& rigging;
  const std::vector<double>& params;
  int n;              // lip samples per patch side
  double protrusion;  // mm forward per unit protrusion weight
  LipSurface lips;
};

// The lips' control points moved by the jaw and the muscles, then forward by the
// protrusion their narrowing calls for (as MouthModel), and the surface at n samples.
Posing poseLips(const FaceModel& face, const HeadRigging& rigging, const std::vector<double>& params, int n) {
  std::vector<Vec3> control(rigging.lips.size());
  rigging.lips.deform(params.data(), control.data());
  const double protrusion =
      protrusionAmount(face.rig.protrusion, rigging.rest_width, mouthWidth(face.rig, control.data()));
  rigging.lips.protrude(protrusion, control.data());
  return {face.head, rigging, params, n, protrusion, rigging.tessellation(n)->evaluate(control)};
}

// The lips open the mesh, so their vertex indices hold in it.
void appendLips(const LipSurface& lips, PosedFace& posed) {
  TriangleMesh& out = posed.mesh;
  out.positions = lips.mesh.positions;
  out.materials = lips.mesh.materials;
  out.triangles = lips.mesh.triangles;
  posed.lips = {0, unsigned(out.positions.size()), 0, out.triangles.size()};
  posed.lip_ring = lips.outer_ring;
}

// Appends a part that meets the lips at `seam`, at its posed positions: with the lips at
// the seam's own rate its ring is the lips' loop (merged); at another rate the ring and
// its strip are left out (the caller zips the band to the loop). Returns each rest
// vertex's index in the mesh (~0u for the ring left out).
std::vector<unsigned> appendAtSeam(const TriangleMesh& rest, const std::vector<glm::vec3>& posed,
                                   const LipSeam& seam, const std::vector<unsigned>& loop, int n,
                                   TriangleMesh& out, PosedFace::Part& part) {
  const bool sameRate = n == seam.samples;
  std::vector<unsigned> remap(posed.size(), ~0u);
  std::vector<bool> skipped(posed.size(), false);
  for (size_t k = 0; k < seam.ring.size(); ++k) {
    if (sameRate) remap[seam.ring[k]] = loop[k];
    skipped[seam.ring[k]] = !sameRate;
  }
  part.first_vertex = static_cast<unsigned>(out.positions.size());
  for (unsigned v = 0; v < posed.size(); ++v) {
    if (remap[v] != ~0u || skipped[v]) continue;
    remap[v] = static_cast<unsigned>(out.positions.size());
    out.positions.push_back(posed[v]);
    out.materials.push_back(rest.materials[v]);
  }
  part.end_vertex = static_cast<unsigned>(out.positions.size());
  part.first_triangle = out.triangles.size();
  for (size_t t = 0; t < rest.triangles.size(); ++t) {
    if (!sameRate && seam.strip[t]) continue;
    const auto& tri = rest.triangles[t];
    out.triangles.emplace_back(remap[tri.x], remap[tri.y], remap[tri.z]);
  }
  part.end_triangle = out.triangles.size();
  return remap;
}

std::vector<unsigned> mapped(const std::vector<unsigned>& vertices, const std::vector<unsigned>& remap) {
  std::vector<unsigned> out;
  for (unsigned v : vertices) out.push_back(remap[v]);
  return out;
}

// The posed skin: each skin vertex's index in the mesh and its position.
struct PosedSkin {
  std::vector<unsigned> remap;
  std::vector<glm::vec3> positions;
};

// The skin: the rig on the face, the lids, then its ring on the lips' outer ring (or at
// another rate, its band zipped to it).
PosedSkin appendSkin(const Posing& p, PosedFace& posed) {
  const Skin& skin = p.head.skin;
  std::vector<glm::vec3> moved = toGlm(p.rigging.skin.deform(p.params.data(), p.protrusion));
  for (int e = 0; e < 2; ++e) closeLid(skin.eye_openings[e], p.head.eyes.centres[e], p.params[p.rigging.blink], moved);
  TriangleMesh& out = posed.mesh;
  std::vector<unsigned> remap = appendAtSeam(skin.mesh, moved, skin.mouth, p.lips.outer_ring, p.n, out, posed.skin);
  posed.seam.first_triangle = out.triangles.size();
  if (p.n != skin.mouth.samples)
    zipAround(mapped(skin.mouth.band, remap), skin.mouth.band_forward, p.lips.outer_ring, out.positions,
              out.triangles);
  posed.seam.end_triangle = out.triangles.size();
  return {std::move(remap), std::move(moved)};
}

// The skin's rest tints on its vertices in the mesh (those merged into the lips' ring are
// the lips'), 1 on every other part's; none when the head has none.
void carrySkinTints(const TriangleMesh& skin, const PosedSkin& posed_skin, PosedFace& posed) {
  if (skin.skin_tints.size() != skin.positions.size()) return;
  std::vector<glm::vec3>& tints = posed.mesh.skin_tints;
  tints.assign(posed.mesh.positions.size(), glm::vec3(1.f));
  for (size_t v = 0; v < skin.skin_tints.size(); ++v) {
    const unsigned k = posed_skin.remap[v];
    if (k >= posed.skin.first_vertex && k < posed.skin.end_vertex) tints[k] = skin.skin_tints[v];
  }
}

// The cavity: all muscles at its front, the jaw alone behind; its ring on the lips' inner
// lines (or at another rate, the ring behind zipped to them).
void appendCavity(const Posing& p, PosedFace& posed) {
  const Cavity& cavity = p.head.cavity;
  const std::vector<glm::vec3> moved = toGlm(p.rigging.cavity.deform(p.params.data(), p.protrusion));
  const std::vector<unsigned> inner = innerRing(p.lips);
  TriangleMesh& out = posed.mesh;
  const std::vector<unsigned> remap = appendAtSeam(cavity.mesh, moved, cavity.mouth, inner, p.n, out, posed.cavity);
  posed.cavity_seam.first_triangle = out.triangles.size();
  if (p.n != cavity.mouth.samples)
    zipRings(mapped(cavity.mouth.band, remap), cavity.mouth.samples, cavity.mouth.band_forward, inner, p.n,
             out.triangles);
  posed.cavity_seam.end_triangle = out.triangles.size();
}

// A part of `out` begun: its first vertex and triangle, before its positions are appended.
PosedFace::Part beginPart(const TriangleMesh& out) {
  return {unsigned(out.positions.size()), 0, out.triangles.size(), 0};
}

// The part's ends: all of `out` appended since it began.
void finishPart(const TriangleMesh& out, PosedFace::Part& part) {
  part.end_vertex = unsigned(out.positions.size());
  part.end_triangle = out.triangles.size();
}

// Ends `part` once its positions are in `out`: `shape`'s materials and triangles (indices
// from the part's first vertex) appended, and the part's ends set.
void endPart(const TriangleMesh& shape, PosedFace::Part& part, TriangleMesh& out) {
  out.materials.insert(out.materials.end(), shape.materials.begin(), shape.materials.end());
  for (const auto& t : shape.triangles) out.triangles.push_back(t + glm::uvec3(part.first_vertex));
  finishPart(out, part);
}

// The eye sockets' linings behind the lid margins (skin: the skin's indices in the mesh).
void appendSocketLinings(const Head& head, const std::vector<unsigned>& skin, PosedFace& posed) {
  TriangleMesh& out = posed.mesh;
  posed.linings = beginPart(out);
  for (int e = 0; e < 2; ++e) {
    const EyeOpening& eye = head.skin.eye_openings[e];
    posed.upper_margin[e] = mapped(eye.upper, skin);
    posed.lower_margin[e] = mapped(eye.lower, skin);
    addSocketLining(head.eyes.centres[e], posed.upper_margin[e], posed.lower_margin[e], eye.forward,
                    head.eyes.radius + 0.35, out);
  }
  finishPart(out, posed.linings);
}

// Appends `rest` moved by a deformer (or as it is) and its triangles; returns the part.
PosedFace::Part appendMoved(const TriangleMesh& rest, const Deformer* deformer, const double* params,
                            TriangleMesh& out) {
  PosedFace::Part part = beginPart(out);
  if (deformer) {
    std::vector<Vec3> moved(deformer->size());
    deformer->deform(params, moved.data());
    for (const Vec3& p : moved) out.positions.push_back(toGlm(p));
  } else {
    out.positions.insert(out.positions.end(), rest.positions.begin(), rest.positions.end());
  }
  endPart(rest, part, out);
  return part;
}

// The tongue: its rest and target shapes turned by the jaw, blended by tongue_tip_up and
// tongue_out, the latter as far as the jaw lets it out (face/detail/tongue.h).
void appendTongue(const Posing& p, PosedFace& posed) {
  const HeadRigging& r = p.rigging;
  const double up = p.params[r.tip_up];
  const double out = p.params[r.out] * std::clamp(p.params[r.jaw] / kTongueOutJaw, 0.0, 1.0);
  std::vector<Vec3> rest(r.tongue.size()), raised(r.tongue.size()), pushed(r.tongue.size());
  r.tongue.deform(p.params.data(), rest.data());
  if (up > 0) r.tongue_tip_up.deform(p.params.data(), raised.data());
  if (out > 0) r.tongue_out.deform(p.params.data(), pushed.data());
  TriangleMesh& mesh = posed.mesh;
  posed.tongue = beginPart(mesh);
  for (size_t i = 0; i < rest.size(); ++i) {
    Vec3 q = rest[i];
    if (up > 0) q += up * (raised[i] - rest[i]);
    if (out > 0) q += out * (pushed[i] - rest[i]);
    mesh.positions.push_back(toGlm(q));
  }
  endPart(p.head.tongue.rest, posed.tongue, mesh);
}

// A layer on the posed skin (the brows, the hair).
PosedFace::Part appendLayer(const SkinLayer& layer, const TriangleMesh& skin, const PosedSkin& posed_skin,
                            TriangleMesh& out) {
  PosedFace::Part part = beginPart(out);
  for (const SkinAnchor& a : layer.anchors) out.positions.push_back(anchoredPosition(a, skin.triangles, posed_skin.positions));
  endPart(layer.mesh, part, out);
  return part;
}

// Both eyeballs turned toward the focus, the pupils dilated.
void appendEyeballs(const Posing& p, const glm::vec3& focus, PosedFace& posed) {
  TriangleMesh& out = posed.mesh;
  posed.eyeballs = beginPart(out);
  EyeballOptions options;
  options.radius = p.head.eyes.radius;
  for (int e = 0; e < 2; ++e) {
    posed.pupil[e] = static_cast<unsigned>(out.positions.size());
    append(out, eyeball(p.head.eyes.centres[e], Vec3(focus.x, focus.y, focus.z), p.params[p.rigging.pupil], options));
  }
  finishPart(out, posed.eyeballs);
}

// The head's rigging; throws when it has none.
const HeadRigging& boundRigging(const FaceModel& face) {
  if (!face.head.rigging) throw std::runtime_error("face model: the head is not bound to a rig");
  return *face.head.rigging;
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

FaceModel makeFace(const HeadOptions& options) {
  const HeadProportions standard;
  const HeadProportions& p = options.proportions;
  Rig rig = defaultRig();
  if (p.face_width != standard.face_width || p.face_length != standard.face_length ||
      p.nose_size != standard.nose_size)
    rig = placeRig(rig, HeadShape(p).landmarks());
  return {buildHead(options, rig), rig};
}

TriangleMesh poseMesh(const FaceModel& face, const Pose& pose, const PoseOptions& options) {
  return poseFace(face, pose, options).mesh;
}

PosedFace poseFace(const FaceModel& face, const Pose& pose, const PoseOptions& options) {
  const HeadRigging& bound = boundRigging(face);
  const int n = options.lip_samples;
  if (n < 2 || n > 64) throw std::runtime_error("lip_samples must be 2..64, got " + std::to_string(n));
  const std::vector<double> params = parameterVector(face.rig, pose);
  if (bound.parameters != face.rig.parameters() || bound.lips.size() != static_cast<int>(face.rig.lips.control.size()))
    throw std::runtime_error("face model: the head is bound to another rig (see bindHead)");
  const Posing posing = poseLips(face, bound, params, n);
  PosedFace posed;
  appendLips(posing.lips, posed);
  const PosedSkin skin = appendSkin(posing, posed);
  appendCavity(posing, posed);
  appendSocketLinings(face.head, skin.remap, posed);
  const TriangleMesh& upper = face.head.teeth.upper, &lower = face.head.teeth.lower;
  posed.upper_teeth = appendMoved(upper, nullptr, params.data(), posed.mesh);
  posed.lower_teeth = appendMoved(lower, &bound.lower_teeth, params.data(), posed.mesh);
  appendTongue(posing, posed);
  posed.brows = appendLayer(face.head.brows, face.head.skin.mesh, skin, posed.mesh);
  posed.hair = appendLayer(face.head.hair, face.head.skin.mesh, skin, posed.mesh);
  posed.shoulders = appendMoved(face.head.shoulders, nullptr, params.data(), posed.mesh);
  appendEyeballs(posing, options.focus, posed);
  carrySkinTints(face.head.skin.mesh, skin, posed);
  computeNormals(posed.mesh);
  return posed;
}

}  // namespace phonoscope::face
