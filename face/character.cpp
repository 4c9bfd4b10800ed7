#include "face/character.h"

#include "face/detail/character_rigging.h"
#include "face/detail/mouth_cut.h"
#include "face/skin_tint.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <set>
#include <stdexcept>

namespace phonoscope::face {

namespace {

constexpr double kInteriorDepth_mm = 40;  // a mouth bag or teeth lie within this behind the lips

Vec3 toVec(const glm::vec3& p) { return Vec3(p.x, p.y, p.z); }
glm::vec3 toGlm(const Vec3& p) { return glm::vec3(p.x(), p.y(), p.z()); }

// The least-squares similarity from `from` to `to` (same names), as in the header.
Similarity fitSimilarity(const std::vector<Vec3>& from, const std::vector<Vec3>& to, const std::string& source) {
  Vec3 cf = Vec3::Zero(), ct = Vec3::Zero();
  for (size_t i = 0; i < from.size(); ++i) cf += from[i] / double(from.size()), ct += to[i] / double(to.size());
  double cross = 0, spread = 0;
  for (size_t i = 0; i < from.size(); ++i) cross += (from[i] - cf).dot(to[i] - ct), spread += (from[i] - cf).squaredNorm();
  if (!(spread > 0) || !(cross > 0))
    throw std::runtime_error(source + ": the landmarks are degenerate (all at one point, or mirrored)");
  Similarity s;
  s.scale = cross / spread;
  s.shift = ct - s.scale * cf;
  return s;
}

// The landmarks in the face frame, and the fit's bend per landmark.
std::map<std::string, Vec3> toFaceFrame(const std::map<std::string, Vec3>& landmarks, const std::string& source,
                                        Character& character) {
  const Rig standard = defaultRig();
  for (const std::string& name : requiredLandmarks())
    if (!landmarks.count(name)) throw std::runtime_error(source + ": landmark '" + name + "' is missing");

  std::vector<Vec3> from, to;
  for (const auto& [name, p] : landmarks) {
    auto it = standard.landmarks.find(name);
    if (it == standard.landmarks.end()) throw std::runtime_error(source + ": '" + name + "' is not a rig landmark");
    if (!p.allFinite()) throw std::runtime_error(source + ": landmark '" + name + "' is not finite");
    from.push_back(p), to.push_back(it->second);
  }
  if (from.size() < 5)
    throw std::runtime_error(source + ": " + std::to_string(from.size()) + " landmarks; a head needs at least 5");
  character.to_face = fitSimilarity(from, to, source);
  std::map<std::string, Vec3> out;
  CharacterFit& fit = character.fit;
  for (const auto& [name, p] : landmarks) {
    LandmarkFit& f = fit.landmarks[name];
    f.head = p, f.face = character.to_face(p);
    f.bend_mm = (f.face - standard.landmarks.at(name)).norm();
    fit.mean_bend_mm += f.bend_mm / double(landmarks.size());
    if (f.bend_mm >= fit.worst_bend_mm) fit.worst_bend_mm = f.bend_mm, fit.worst = name;
    out[name] = f.face;
  }
  return out;
}

// The vertex nearest `p`.
unsigned nearestVertex(const TriangleMesh& mesh, const Vec3& p) {
  unsigned best = 0;
  double d = 1e300;
  for (unsigned v = 0; v < mesh.positions.size(); ++v)
    if (double e = (toVec(mesh.positions[v]) - p).squaredNorm(); e < d) d = e, best = v;
  return best;
}

// The length of the shortest path along the mesh's edges from `from` to `to` (Dijkstra),
// or `reach` when it is longer than that.
double edgePath(const TriangleMesh& mesh, unsigned from, unsigned to, double reach) {
  std::vector<std::vector<unsigned>> next(mesh.positions.size());
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) next[t[e]].push_back(t[(e + 1) % 3]), next[t[(e + 1) % 3]].push_back(t[e]);
  std::vector<double> dist(mesh.positions.size(), reach);
  using Item = std::pair<double, unsigned>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[from] = 0, queue.push({0, from});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (v == to) return d;
    if (d > dist[v]) continue;
    for (unsigned w : next[v])
      if (double e = d + glm::distance(mesh.positions[v], mesh.positions[w]); e < dist[w]) dist[w] = e, queue.push({e, w});
  }
  return reach;
}

// The vertices of the open slit's edges (edges of one triangle) between the mouth corners,
// within a third of the mouth's width of the line joining them.
std::vector<unsigned> slitVertices(const TriangleMesh& head, const std::map<std::string, Vec3>& landmarks) {
  const Vec3 r = landmarks.at("mouth_corner_r"), l = landmarks.at("mouth_corner_l");
  const double width = (l - r).norm();
  std::set<std::pair<unsigned, unsigned>> edges;
  for (const auto& t : head.triangles)
    for (int e = 0; e < 3; ++e) edges.insert({t[e], t[(e + 1) % 3]});
  std::vector<unsigned> out;
  for (const auto& [a, b] : edges) {
    const Vec3 p = toVec(head.positions[a]);
    const double along = (p - r).dot(l - r) / (width * width);
    if (!edges.count({b, a}) && along > -0.05 && along < 1.05 && (p - (r + along * (l - r))).norm() < width / 3)
      out.push_back(a);
  }
  return out;
}

// Which lip each vertex near the slit belongs to: above the slit (at the slit vertex nearest
// in x) the upper, below it the lower; a vertex on the slit takes its neighbours' side.
std::vector<int> lipSides(const TriangleMesh& head, const std::vector<unsigned>& slit) {
  std::vector<int> side(head.positions.size(), 0);
  if (slit.empty()) return side;
  std::vector<double> offset(head.positions.size(), 0);
  for (unsigned v = 0; v < head.positions.size(); ++v) {
    unsigned nearest = slit.front();
    for (unsigned s : slit)
      if (std::abs(head.positions[s].x - head.positions[v].x) < std::abs(head.positions[nearest].x - head.positions[v].x)) nearest = s;
    offset[v] = head.positions[v].y - head.positions[nearest].y;
    side[v] = offset[v] > 0.3 ? 1 : offset[v] < -0.3 ? -1 : 0;
  }
  std::vector<double> pull(head.positions.size(), 0);
  for (const auto& t : head.triangles)
    for (int e = 0; e < 3; ++e)
      if (side[t[e]] == 0) pull[t[e]] += offset[t[(e + 1) % 3]] + offset[t[(e + 2) % 3]];
  for (unsigned v = 0; v < head.positions.size(); ++v)
    if (side[v] == 0) side[v] = pull[v] > 0 ? 1 : pull[v] < 0 ? -1 : 0;
  return side;
}

// The lips must be parted: by an open slit, or, closed over a mouth bag, so that over the
// head's surface the way from the upper lip's midpoint to the lower one's goes round the
// mouth corners or through the bag, more than kPartedDetour times their distance; lips that
// are one surface across the mouth are crossed almost straight.
constexpr double kPartedDetour = 2;
void requireMouthOpening(const TriangleMesh& head, const std::map<std::string, Vec3>& landmarks,
                         const std::string& source) {
  if (!slitVertices(head, landmarks).empty()) return;
  const unsigned upper = nearestVertex(head, landmarks.at("upper_lip")), lower = nearestVertex(head, landmarks.at("lower_lip"));
  const double straight = glm::distance(head.positions[upper], head.positions[lower]);
  const double way = edgePath(head, upper, lower, kPartedDetour * straight);
  if (way < kPartedDetour * straight)
    throw std::runtime_error(source + ": no mouth opening: the lips are one surface (" + std::to_string(int(std::lround(way))) +
                             " mm over it from the upper lip to the lower); they must be parted by a slit");
}

// The line the lips part along: the open slit's vertices; or, when the lips touch, their
// contact line (face/detail/mouth_cut.h), a fold cut open into a slit first.
std::vector<unsigned> openMouth(Character& c, const std::map<std::string, Vec3>& landmarks) {
  if (std::vector<unsigned> slit = slitVertices(c.head, landmarks); !slit.empty()) return slit;
  const ContactLine line = findContactLine(c.head, c.rig);
  if (line.cut.empty()) return line.vertices;
  c.mouth_cut = line.cut;
  cutMouth(c.head, c.mouth_cut);
  computeNormals(c.head);
  return slitVertices(c.head, landmarks);
}

// Whether a ray from `origin` along `dir` meets a triangle within `reach` (Moller-Trumbore).
bool rayHits(const TriangleMesh& mesh, const Vec3& origin, const Vec3& dir, double reach) {
  for (const auto& t : mesh.triangles) {
    const Vec3 a = toVec(mesh.positions[t.x]), e1 = toVec(mesh.positions[t.y]) - a, e2 = toVec(mesh.positions[t.z]) - a;
    const Vec3 p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) continue;
    const Vec3 s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = dir.dot(q) / det, d = e2.dot(q) / det;
    if (v >= 0 && u + v <= 1 && d > 0 && d < reach) return true;
  }
  return false;
}

// Whether something (a mouth bag, teeth) lies behind the lips: a ray back from the middle
// of the inner lip line meets the mesh.
bool hasMouthInterior(const TriangleMesh& head, const Rig& rig) {
  const Vec3 centre = evaluatePatch(rig.lips, rig.lips.control.data(), kUpperRight, 0.0, 1.0);
  const double scale = mouthWidth(rig, rig.lips.control.data()) / 50;
  return rayHits(head, centre - Vec3(0, 0, 3 * scale), Vec3(0, 0, -1), kInteriorDepth_mm * scale);
}

void summariseLips(Character& c) {
  CharacterFit& fit = c.fit;
  fit.lip_vertices = 0, fit.lip_rms_mm = 0, fit.lip_max_mm = 0;
  for (const BoundVertex& b : c.lips) {
    if (b.share < 1) continue;
    ++fit.lip_vertices;
    fit.lip_rms_mm += b.offset.squaredNorm();
    fit.lip_max_mm = std::max(fit.lip_max_mm, b.offset.norm());
  }
  if (fit.lip_vertices) fit.lip_rms_mm = std::sqrt(fit.lip_rms_mm / fit.lip_vertices);
}

// When the mesh brings no materials of its own: vertices on the lips take the lip
// material, and behind touching lips (no slit) the mouth's inside takes the cavity's on the
// head's skin and the teeth's on its small parts (teeth, tongue).
void markMouth(Character& c) {
  for (Material m : c.head.materials)
    if (m != Material::Skin) return;
  for (const BoundVertex& b : c.lips)
    if (b.offset.norm() < 1.0) c.head.materials[b.vertex] = Material::Lip;
  const std::vector<unsigned> inside = mouthInterior(c.head, c.rig, findContactLine(c.head, c.rig));
  if (inside.empty()) return;
  std::vector<bool> skin(c.head.positions.size(), false);
  const auto parts = connectedParts(c.head);
  for (unsigned v : parts.front()) skin[v] = true;
  for (unsigned v : inside) c.head.materials[v] = skin[v] ? Material::Cavity : Material::Teeth;
}

}  // namespace

const std::vector<std::string>& requiredLandmarks() {
  static const std::vector<std::string> names = {"mouth_corner_l", "mouth_corner_r", "upper_lip", "lower_lip"};
  return names;
}

Character rigCharacter(const TriangleMesh& head, const std::map<std::string, Vec3>& landmarks,
                       const std::string& source, const std::string& landmarks_from) {
  Character c;
  c.fit.landmarks_from = landmarks_from;
  c.mesh_digest = meshDigest(head);
  const std::map<std::string, Vec3> placed =
      toFaceFrame(landmarks, landmarks_from == "render" ? source : landmarks_from, c);
  c.rig = placeRig(defaultRig(), placed);
  c.head = head;
  for (auto& p : c.head.positions) p = toGlm(c.to_face(toVec(p)));
  computeNormals(c.head);
  c.lips = bindLips(c.rig.lips, c.head, lipSides(c.head, openMouth(c, placed)));
  requireMouthOpening(c.head, placed, source);
  c.added_teeth = c.added_cavity = !hasMouthInterior(c.head, c.rig);
  summariseLips(c);
  bindCharacter(c);
  return c;
}

void bindCharacter(Character& c) {
  markMouth(c);
  c.head.skin_tints.clear();
  const auto& names = skinTintLandmarks();
  if (std::all_of(names.begin(), names.end(), [&](const std::string& n) { return c.rig.landmarks.count(n) > 0; }))
    c.head.skin_tints = skinTints(c.head.positions, c.rig.landmarks);
  c.rigging = std::make_shared<const CharacterRigging>(c);
}

Character defaultCharacter() {
  Character c;
  c.builtin = defaultFace();
  c.rig = c.builtin->rig;
  c.fit.landmarks_from = "built-in";
  return c;
}

TriangleMesh poseCharacter(const Character& c, const Pose& pose, const PoseOptions& options) {
  if (c.builtin) return poseMesh(*c.builtin, pose, options);
  const CharacterRigging& r = *c.rigging;
  const std::vector<double> params = parameterVector(c.rig, pose);
  std::vector<Vec3> control(r.lips.size());
  r.lips.deform(params.data(), control.data());
  const double protrusion = protrusionAmount(c.rig.protrusion, r.rest_width, mouthWidth(c.rig, control.data()));
  r.lips.protrude(protrusion, control.data());

  TriangleMesh out = c.head;
  std::vector<Vec3> moved(r.skin.size());
  r.skin.deform(params.data(), moved.data());
  r.skin.protrude(protrusion, moved.data());
  for (size_t i = 0; i < moved.size(); ++i) out.positions[r.skin_vertices[i]] = toGlm(moved[i]);
  moved.assign(r.parts.size(), Vec3::Zero());
  r.parts.deform(params.data(), moved.data());
  for (size_t i = 0; i < moved.size(); ++i) out.positions[r.part_vertices[i]] = toGlm(moved[i]);
  for (const BoundVertex& b : c.lips) {
    const Vec3 skin = toVec(out.positions[b.vertex]);
    out.positions[b.vertex] = toGlm(skin + b.share * (boundPosition(c.rig.lips, control, b) - skin));
  }
  if (r.teeth) {
    append(out, r.teeth->upper);
    TriangleMesh lower = r.teeth->lower;
    moved.assign(r.lower_teeth->size(), Vec3::Zero());
    r.lower_teeth->deform(params.data(), moved.data());
    for (size_t i = 0; i < moved.size(); ++i) lower.positions[i] = toGlm(moved[i]);
    append(out, lower);
  }
  if (r.cavity) {
    TriangleMesh cavity = r.cavity->mesh;
    const std::vector<Vec3> bag = r.cavity_deformer->deform(params.data(), protrusion);
    for (size_t i = 0; i < bag.size(); ++i) cavity.positions[i] = toGlm(bag[i]);
    append(out, cavity);
  }
  computeNormals(out);
  return out;
}

}  // namespace phonoscope::face
