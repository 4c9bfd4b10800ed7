#include "face/detail/cavity.h"

#include "face/detail/topology.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

namespace {

// Rings behind the inner lip line (mm, relative to its centre): how far back, how high the
// upper and lower halves open at the midline, how wide relative to the mouth, how much of
// the lip line's backward curve toward the corners the ring keeps, and how much further
// back it sits at the corners (the cheeks are thick there).
struct Section {
  double back, up, down, width, curve, side;
};
const Section kSections[] = {{3.5, 5, 5, 0.95, 0.9, 4},    {6, 13, 14, 1.0, 0.7, 5},
                             {16, 17, 19, 1.2, 0.35, 4},  {30, 18, 18, 1.35, 0.1, 2},
                             {47, 16, 16, 1.4, 0.0, 0},   {58, 12, 12, 1.15, 0.0, 0}};
constexpr double kPoleBack = 66;

// The bag's vertices as they are added, with their weights.
class Bag {
 public:
  Bag(const Rig& rig, int m, Cavity& cavity) : m_(m), cavity_(cavity) {
    const auto& lips = rig.lips;
    centre_ = lips.control[controlIndex(lips, kUpperRight, 3, 0)];
    const Vec3 l = lips.control[rig.corner_l], r = lips.control[rig.corner_r];
    mid_x_ = 0.5 * (l.x() + r.x()), half_width_ = 0.5 * (l.x() - r.x());
    for (int k = 0; k < count(); ++k) front_.push_back(ringPoint(rig, k, m, 1));
  }

  int count() const { return 4 * (m_ - 1); }
  const Vec3& centre() const { return centre_; }
  double midX() const { return mid_x_; }

  unsigned add(const Vec3& p, double jaw, double protrusion, double share) {
    cavity_.mesh.positions.emplace_back(p.x(), p.y(), p.z());
    cavity_.weights.jaw.push_back(jaw);
    cavity_.weights.protrusion.push_back(protrusion);
    cavity_.weights.muscle_share.push_back(share);
    return static_cast<unsigned>(cavity_.mesh.positions.size() - 1);
  }

  // The front ring on the inner lip lines, with the lips' weights.
  std::vector<unsigned> frontRing() {
    std::vector<unsigned> ring;
    for (const RingPoint& q : front_) ring.push_back(add(q.position, q.jaw, q.protrusion, 1));
    return ring;
  }

  // Ring j behind the front (kSections[j]): the jaw weight blends from the lips' to the
  // halves' (upper 0, corners 0.5, lower 1), protrusion and muscles let go.
  std::vector<unsigned> ringBehind(int j) {
    const Section& s = kSections[j];
    const double blend = std::min(1.0, j / 2.0);
    const int half = 2 * (m_ - 1);
    std::vector<unsigned> ring;
    for (int k = 0; k < count(); ++k) {
      const Vec3& q = front_[k].position;
      double a = std::clamp((q.x() - mid_x_) / half_width_, -1.0, 1.0);
      bool corner = k == 0 || k == half, upper = k < half;
      double open = std::pow(std::max(1 - std::pow(std::abs(a), 3), 0.0), 0.6);
      Vec3 p{mid_x_ + a * half_width_ * s.width,
             centre_.y() + (corner ? 0 : (upper ? s.up : -s.down) * open),
             centre_.z() - s.back + (q.z() - centre_.z()) * s.curve - s.side * a * a};
      double jaw = corner ? 0.5 : (upper ? 0.0 : 1.0);
      ring.push_back(add(p, front_[k].jaw + blend * (jaw - front_[k].jaw),
                         front_[k].protrusion * std::max(0.0, 1 - (j + 1) / 2.5),
                         std::clamp(1 - 0.5 * j, 0.0, 1.0)));
    }
    return ring;
  }

 private:
  int m_;
  Cavity& cavity_;
  Vec3 centre_;  // the inner lip line's centre
  double mid_x_, half_width_;
  std::vector<RingPoint> front_;
};

// Quads between consecutive rings, then a fan to the pole.
void addBagTriangles(const std::vector<std::vector<unsigned>>& rings, unsigned pole,
                     std::vector<glm::uvec3>& triangles) {
  const size_t count = rings[0].size();
  for (size_t j = 0; j + 1 < rings.size(); ++j)
    for (size_t k = 0; k < count; ++k) {
      unsigned a = rings[j][k], b = rings[j][(k + 1) % count];
      unsigned c = rings[j + 1][k], d = rings[j + 1][(k + 1) % count];
      triangles.emplace_back(a, c, d), triangles.emplace_back(a, d, b);
    }
  for (size_t k = 0; k < count; ++k) triangles.emplace_back(rings.back()[k], pole, rings.back()[(k + 1) % count]);
}

// Face the inside of the bag (the mouth's air), judged at the widest ring.
void orientInward(const glm::vec3& inside, int count, TriangleMesh& mesh) {
  const glm::uvec3 probe = mesh.triangles[2 * count * 3 + 1];
  const auto& pos = mesh.positions;
  glm::vec3 n = glm::cross(pos[probe.y] - pos[probe.x], pos[probe.z] - pos[probe.x]);
  if (glm::dot(n, inside - pos[probe.x]) < 0)
    for (auto& t : mesh.triangles) std::swap(t.y, t.z);
}

}  // namespace

Cavity buildCavity(const Rig& rig, int m) {
  Cavity cavity;
  Bag bag(rig, m, cavity);
  std::vector<std::vector<unsigned>> rings = {bag.frontRing()};
  for (int j = 0; j < static_cast<int>(std::size(kSections)); ++j) rings.push_back(bag.ringBehind(j));
  const Vec3& centre = bag.centre();
  const unsigned pole = bag.add({bag.midX(), centre.y() - 2, centre.z() - kPoleBack}, 0.5, 0, 0);
  TriangleMesh& mesh = cavity.mesh;
  addBagTriangles(rings, pole, mesh.triangles);
  orientInward(glm::vec3(bag.midX(), centre.y(), centre.z() - kSections[3].back), bag.count(), mesh);
  // The seam: the front ring, its strip the first band of quads, the ring behind.
  LipSeam& seam = cavity.mouth;
  seam.samples = m;
  seam.ring = rings[0];
  seam.band = rings[1];
  seam.strip.assign(mesh.triangles.size(), false);
  std::fill(seam.strip.begin(), seam.strip.begin() + 2 * bag.count(), true);
  seam.band_forward = hasDirectedEdge(offStrip(seam, mesh.triangles), seam.band[0], seam.band[1]);
  mesh.materials.assign(mesh.positions.size(), Material::Cavity);
  computeNormals(mesh);
  return cavity;
}

void followSkin(const Skin& skin, Cavity& cavity) {
  const auto& pos = skin.mesh.positions;
  std::vector<unsigned> face;  // the face's skin about the mouth
  for (unsigned v = 0; v < pos.size(); ++v)
    if (pos[v].z > -25 && std::abs(pos[v].y) < 40 && std::abs(pos[v].x) < 45) face.push_back(v);
  RigWeights& weights = cavity.weights;
  for (size_t i = 0; i < cavity.mesh.positions.size(); ++i) {
    const double share = weights.muscle_share[i];
    if (share <= 0) continue;
    const glm::vec3& p = cavity.mesh.positions[i];
    unsigned nearest = face.front();
    float best = 1e30f;
    for (unsigned v : face) {
      float dx = pos[v].x - p.x, dy = pos[v].y - p.y;
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, nearest = v;
    }
    weights.jaw[i] += share * (skin.weights.jaw[nearest] - weights.jaw[i]);
    weights.protrusion[i] += share * (skin.weights.protrusion[nearest] - weights.protrusion[i]);
  }
}

}  // namespace phonoscope::face
