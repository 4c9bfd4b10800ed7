#include "face/detail/skin.h"

#include "face/detail/head_shape.h"
#include "face/detail/topology.h"

#include <Eigen/Sparse>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace phonoscope::face {

namespace {

using V = Eigen::Vector3d;
constexpr double kDeg = M_PI / 180;

// Grid angles seen from the ray origin: theta about +y from the front (+z) toward +x, phi
// down from +y.
struct Angles {
  double theta, phi;
};
Angles anglesOf(const V& d) { return {std::atan2(d.x(), d.z()), std::acos(std::clamp(d.y() / d.norm(), -1.0, 1.0))}; }
V directionOf(double theta, double phi) {
  return {std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta)};
}

// Angles marching from `start` by steps of step(angle) until `end`; the result excludes
// `start` and stops short of `end` by at least half a step.
std::vector<double> march(double start, double end, const std::function<double(double)>& step) {
  std::vector<double> out;
  double dir = end > start ? 1 : -1, a = start;
  for (;;) {
    double s = step(a);
    if ((end - (a + dir * s)) * dir < 0.5 * s) break;
    a += dir * s;
    out.push_back(a);
  }
  return out;
}

// The two eye openings' margins as points on the eye (SPEC 10: opening ~30 x 10, inner
// corners ~32 apart, the outer corner a little higher), kept to 26.5 x 9.9 so the margins
// can hug an eyeball of radius 12: over the eye's centre the upper margin 4.45 mm above it
// (covering the top 1.5 mm of an iris of radius 6, as a relaxed open eye's lid does), the
// lower 5.4 mm below it (at the iris' lower edge, over its last 0.6 mm).
struct Almond {
  V centre;
  double side;  // +1 left eye (+x), -1 right
  V margin(double t, bool upper) const {
    const double inner = -13.5, outer = 13, inner_y = -0.5, outer_y = 1.5;
    double dx = inner + t * (outer - inner);
    double dy = inner_y + t * (outer_y - inner_y);
    if (upper) dy += 4.0 * std::pow(std::sin(M_PI * std::pow(t, 0.85)), 0.9);
    else dy -= 6.1 * std::pow(std::sin(M_PI * std::pow(t, 1.15)), 0.9);
    const double ax = 14.0, r = 12.6;  // the margin hugs the eyeball (radius 12)
    double dz = r * std::sqrt(std::max(1 - (dx / ax) * (dx / ax) - (dy / r) * (dy / r), 0.0));
    return centre + V{side * dx, dy, dz};
  }
};

struct Slit {
  int row, first, last;  // grid row and columns (first < last) of the slit's end vertices
};

// Rows and columns of the grid (inclusive) where the relaxation moves vertices.
struct Window {
  int row_lo, column_lo, row_hi, column_hi;
  bool contains(int r, int c) const { return r >= row_lo && r <= row_hi && c >= column_lo && c <= column_hi; }
};

// The skin on a grid of rays from inside the head: columns and rows of angles, vertices
// where the rays meet the shape, slits opened for the mouth and the eyes, whose vertices
// are pinned to targets (the lips' rest boundary, the eyes' margins) with the targets' jaw
// and protrusion weights, and the rest relaxed around the pins.
class GridBuilder {
 public:
  GridBuilder(const HeadShape& shape, const HeadOptions& options, const Rig& rig)
      : shape_(shape), options_(options), rig_(rig), origin_(shape.rayOrigin()) {}

  Skin build();

 private:
  Angles anglesAt(const V& p) const { return anglesOf(p - origin_); }
  void layOutColumns(double theta_r, double theta_l);
  void layOutRows(double phi_mouth);
  void addGridVertices();
  unsigned addVertex(int r, int c);
  void pin(unsigned v, const V& at, double jaw, double protrusion);
  void openSlit(const Slit& s);
  void openMouth(const std::vector<RingPoint>& ring, LipSeam& mouth);
  void openEye(int e, EyeOpening& eye);
  int nearestColumn(double theta) const;
  int nearestRow(double phi) const;
  unsigned vertex(int r, int c, bool below) const;
  void addTriangles(Skin& skin) const;
  std::vector<int> unknowns(int& count) const;
  Eigen::MatrixXd pinOffsets() const;
  Eigen::MatrixXd harmonicOffsets(const Skin& skin, const std::vector<int>& unknown, int count) const;
  void relax(Skin& skin) const;
  V clearOfTheEyes(V p) const;
  void orientOutward(Skin& skin) const;

  const HeadShape& shape_;
  const HeadOptions& options_;
  const Rig& rig_;
  V origin_;
  std::vector<double> theta_, phi_;        // column and row angles (rows 0 and last: poles)
  std::vector<std::vector<unsigned>> id_;  // vertex of (row, column), upper copy on slits
  std::map<std::pair<int, int>, unsigned> below_;  // lower copies of slit vertices
  std::vector<Angles> param_;              // per vertex: grid angles
  std::vector<int> vrow_, vcol_;           // per vertex: grid row and column
  std::vector<bool> pinned_;
  std::vector<V> target_;                  // pinned vertices' positions
  std::vector<double> jaw_target_, protrusion_target_;
  std::vector<Window> windows_;            // about the mouth and the eyes
};

void GridBuilder::layOutColumns(double theta_r, double theta_l) {
  const int m = options_.mouth_ring_samples;
  const double face = (theta_l - theta_r) / (2 * (m - 1));
  const double back = options_.back_step_deg * kDeg;
  // Fine over the face and the ears, coarse behind.
  auto step = [&](double a) {
    double x = std::abs(a) / kDeg;
    double coarse = smoothstep(70, 125, x);
    double ear = std::exp(-std::pow((x - 100) / 14, 2));
    return face + (back - face) * coarse * (1 - 0.85 * ear);
  };
  std::vector<double> left = march(theta_l, M_PI, step), right = march(theta_r, -M_PI, step);
  theta_.assign(right.rbegin(), right.rend());
  for (int j = 0; j <= 2 * (m - 1); ++j) theta_.push_back(theta_r + j * face);
  theta_.insert(theta_.end(), left.begin(), left.end());
}

void GridBuilder::layOutRows(double phi_mouth) {
  const double face = options_.face_row_step_deg * kDeg, back = options_.back_step_deg * kDeg;
  auto step = [&](double a) {
    double x = a / kDeg;
    return face + (back - face) * (1 - smoothstep(10, 40, x) + smoothstep(150, 168, x));
  };
  std::vector<double> up = march(phi_mouth, 0, step), down = march(phi_mouth, M_PI, step);
  phi_ = {0};
  phi_.insert(phi_.end(), up.rbegin(), up.rend());
  phi_.push_back(phi_mouth);
  phi_.insert(phi_.end(), down.begin(), down.end());
  phi_.push_back(M_PI);
}

unsigned GridBuilder::addVertex(int r, int c) {
  param_.push_back({theta_[c], phi_[r]});
  vrow_.push_back(r), vcol_.push_back(c);
  pinned_.push_back(false);
  target_.emplace_back(V::Zero());
  jaw_target_.push_back(0), protrusion_target_.push_back(0);
  return static_cast<unsigned>(param_.size() - 1);
}

// One vertex per row and column, one per pole.
void GridBuilder::addGridVertices() {
  const int columns = static_cast<int>(theta_.size()), rows = static_cast<int>(phi_.size());
  id_.assign(rows, std::vector<unsigned>(columns));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      id_[r][c] = (r == 0 || r + 1 == rows) && c > 0 ? id_[r][0] : addVertex(r, c);
}

void GridBuilder::pin(unsigned v, const V& at, double jaw, double protrusion) {
  pinned_[v] = true;
  target_[v] = at;
  jaw_target_[v] = jaw;
  protrusion_target_[v] = protrusion;
}

void GridBuilder::openSlit(const Slit& s) {
  for (int c = s.first + 1; c < s.last; ++c) below_[{s.row, c}] = addVertex(s.row, c);
}

int GridBuilder::nearestColumn(double theta) const {
  int best = 0;
  for (int c = 1; c < int(theta_.size()); ++c)
    if (std::abs(theta_[c] - theta) < std::abs(theta_[best] - theta)) best = c;
  return best;
}

int GridBuilder::nearestRow(double phi) const {
  int best = 1;
  for (int r = 1; r + 1 < int(phi_.size()); ++r)
    if (std::abs(phi_[r] - phi) < std::abs(phi_[best] - phi)) best = r;
  return best;
}

unsigned GridBuilder::vertex(int r, int c, bool below) const {
  const int columns = static_cast<int>(theta_.size());
  c = (c + columns) % columns;
  if (r == 0) return id_[0][0];
  if (r + 1 == int(phi_.size())) return id_[r][0];
  if (below) {
    auto it = below_.find({r, c});
    if (it != below_.end()) return it->second;
  }
  return id_[r][c];
}

// The mouth slit between the corners' columns: upper copies pinned on the upper lip
// boundary, lower copies on the lower, in ring order.
void GridBuilder::openMouth(const std::vector<RingPoint>& ring, LipSeam& mouth) {
  const int m = options_.mouth_ring_samples;
  const Angles cornerR = anglesAt(ring[0].position), cornerL = anglesAt(ring[2 * (m - 1)].position);
  const int mouthRow = nearestRow(0.5 * (cornerR.phi + cornerL.phi));
  const int first = nearestColumn(cornerR.theta);
  const Slit slit{mouthRow, first, first + 2 * (m - 1)};
  openSlit(slit);
  auto pinRing = [&](unsigned v, int k) {
    pin(v, ring[k].position, ring[k].jaw, ring[k].protrusion);
    mouth.ring.push_back(v);
  };
  for (int j = 0; j <= 2 * (m - 1); ++j) pinRing(vertex(mouthRow, first + j, false), j);
  for (int j = 2 * (m - 1) - 1; j >= 1; --j) pinRing(vertex(mouthRow, first + j, true), 4 * (m - 1) - j);
  windows_.push_back({mouthRow - 9, slit.first - 8, mouthRow + 9, slit.last + 8});
}

// An eye slit: the margins pinned on the eyeball, inner to outer canthus, and the upper
// lid above the margin that follows a blink.
void GridBuilder::openEye(int e, EyeOpening& eye) {
  const Almond almond{shape_.landmarks().at(e == 0 ? "eye_l" : "eye_r"), e == 0 ? 1.0 : -1.0};
  const Angles in = anglesAt(almond.margin(0, true)), out = anglesAt(almond.margin(1, true));
  const int cIn = nearestColumn(in.theta), cOut = nearestColumn(out.theta);
  const int row = nearestRow(0.5 * (in.phi + out.phi));
  const Slit slit{row, std::min(cIn, cOut), std::max(cIn, cOut)};
  openSlit(slit);
  const int length = slit.last - slit.first, step = cIn < cOut ? 1 : -1;
  for (int j = 0; j <= length; ++j) {
    int c = cIn + step * j;
    double t = double(j) / length;
    unsigned up = vertex(row, c, false), down = vertex(row, c, true);
    pin(up, almond.margin(t, true), 0, 0);
    if (down != up) pin(down, almond.margin(t, false), 0, 0);
    eye.upper.push_back(up), eye.lower.push_back(down);
    // The upper lid above this column closes with the margin.
    if (j == 0 || j == length) continue;
    for (int k = 0; k <= 6; ++k) {
      eye.lid.push_back(vertex(row - k, c, false));
      eye.lid_column.push_back(j);
    }
  }
  windows_.push_back({row - 7, slit.first - 5, row + 7, slit.last + 5});
}

void GridBuilder::addTriangles(Skin& skin) const {
  const int columns = static_cast<int>(theta_.size()), rows = static_cast<int>(phi_.size());
  auto& tris = skin.mesh.triangles;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      unsigned a = vertex(r, c, true), b = vertex(r, c + 1, true);
      unsigned d = vertex(r + 1, c, false), e = vertex(r + 1, c + 1, false);
      // Diagonals mirrored about the midline so the head is symmetric.
      bool leftHalf = theta_[c] + theta_[(c + 1) % columns] > 0 && c + 1 < columns;
      if (r == 0) {
        tris.emplace_back(a, d, e);
      } else if (r + 2 == rows) {
        tris.emplace_back(a, d, b);
      } else if (leftHalf) {
        tris.emplace_back(a, d, e), tris.emplace_back(a, e, b);
      } else {
        tris.emplace_back(a, d, b), tris.emplace_back(b, d, e);
      }
    }
}

// Per vertex, its index among the relaxation's unknowns (the unpinned vertices inside a
// window), or -1.
std::vector<int> GridBuilder::unknowns(int& count) const {
  std::vector<int> unknown(param_.size(), -1);
  count = 0;
  for (size_t v = 0; v < param_.size(); ++v) {
    if (pinned_[v]) continue;
    for (const Window& w : windows_)
      if (w.contains(vrow_[v], vcol_[v])) {
        unknown[v] = count++;
        break;
      }
  }
  return unknown;
}

// The pins' offsets from the plain grid, per vertex (zero where not pinned): theta, phi,
// radius along the ray, jaw weight and protrusion weight.
Eigen::MatrixXd GridBuilder::pinOffsets() const {
  const int n = static_cast<int>(param_.size());
  Eigen::MatrixXd pin = Eigen::MatrixXd::Zero(n, 5);
  for (int v = 0; v < n; ++v) {
    if (!pinned_[v]) continue;
    Angles a = anglesAt(target_[v]);
    double dtheta = std::remainder(a.theta - param_[v].theta, 2 * M_PI);
    double radius = shape_.outermostHit(origin_, directionOf(a.theta, a.phi), 300);
    pin.row(v) << dtheta, a.phi - param_[v].phi, (target_[v] - origin_).norm() - radius,
        jaw_target_[v] - jawWeight(rig_, target_[v]),
        protrusion_target_[v] - protrusionWeight(rig_, target_[v]);
  }
  return pin;
}

// The lids never dip into the eyeball (the margins hug it at 12.6 mm).
V GridBuilder::clearOfTheEyes(V p) const {
  for (const char* eye : {"eye_l", "eye_r"}) {
    const V& c = shape_.landmarks().at(eye);
    const double clearance = shape_.eyeRadius() + 0.45;
    if ((p - c).norm() < clearance) p = c + (p - c).normalized() * clearance;
  }
  return p;
}

// Harmonic fill (uniform Laplacian over the mesh's edges) of the pins' offsets into the
// unknowns, the unpinned vertices of the windows around them; zero at the windows' edges.
Eigen::MatrixXd GridBuilder::harmonicOffsets(const Skin& skin, const std::vector<int>& unknown,
                                             int count) const {
  std::vector<std::vector<unsigned>> neighbours = adjacencyList(skin.mesh.triangles, param_.size());
  for (auto& nb : neighbours) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  const Eigen::MatrixXd pin = pinOffsets();
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 5);
  for (size_t v = 0; v < param_.size(); ++v) {
    if (unknown[v] < 0) continue;
    entries.emplace_back(unknown[v], unknown[v], double(neighbours[v].size()));
    for (unsigned w : neighbours[v]) {
      if (unknown[w] >= 0) entries.emplace_back(unknown[v], unknown[w], -1.0);
      else if (pinned_[w]) rhs.row(unknown[v]) += pin.row(w);
    }
  }
  Eigen::SparseMatrix<double> laplacian(count, count);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success) throw std::runtime_error("head: grid relaxation failed");
  return solver.solve(rhs);
}

// Every vertex placed on the shape along its ray, turned by the filled offsets, with the
// rig's weights plus the filled offsets; the pinned ones at their targets.
void GridBuilder::relax(Skin& skin) const {
  const int n = static_cast<int>(param_.size());
  int count = 0;
  const std::vector<int> unknown = unknowns(count);
  const Eigen::MatrixXd offsets = harmonicOffsets(skin, unknown, count);
  RigWeights& weights = skin.weights;
  weights.jaw.resize(n);
  weights.protrusion.resize(n);
  auto& pos = skin.mesh.positions;
  pos.resize(n);
  for (int v = 0; v < n; ++v) {
    if (pinned_[v]) {
      pos[v] = glm::vec3(target_[v].x(), target_[v].y(), target_[v].z());
      weights.jaw[v] = jaw_target_[v];
      weights.protrusion[v] = protrusion_target_[v];
      continue;
    }
    Eigen::RowVectorXd off = unknown[v] >= 0 ? Eigen::RowVectorXd(offsets.row(unknown[v]))
                                             : Eigen::RowVectorXd::Zero(5);
    V d = directionOf(param_[v].theta + off[0], param_[v].phi + off[1]);
    V p = clearOfTheEyes(origin_ + (shape_.outermostHit(origin_, d, 300) + off[2]) * d);
    pos[v] = glm::vec3(p.x(), p.y(), p.z());
    weights.jaw[v] = std::clamp(jawWeight(rig_, p) + off[3], 0.0, 1.0);
    weights.protrusion[v] = std::clamp(protrusionWeight(rig_, p) + off[4], 0.0, 1.0);
  }
}

// Outward winding (away from the ray origin), judged on one triangle.
void GridBuilder::orientOutward(Skin& skin) const {
  const auto& pos = skin.mesh.positions;
  const glm::uvec3 probe = skin.mesh.triangles[skin.mesh.triangles.size() / 2];
  glm::vec3 o(origin_.x(), origin_.y(), origin_.z());
  glm::vec3 n = glm::cross(pos[probe.y] - pos[probe.x], pos[probe.z] - pos[probe.x]);
  if (glm::dot(n, pos[probe.x] - o) < 0)
    for (auto& t : skin.mesh.triangles) std::swap(t.y, t.z);
}

// Softens the jaw's hold where the lower face meets the neck and the ear (behind the cheek
// and under the jaw): the weights there diffuse over the skin for a few centimetres, so
// opening the jaw stretches that skin instead of folding it. The face in front keeps the
// rig's weights (jawWeight and the lips' at the ring).
void softenJawBehind(Skin& skin) {
  const auto& pos = skin.mesh.positions;
  const std::vector<std::vector<unsigned>> neighbours = adjacencyList(skin.mesh.triangles, pos.size());
  std::vector<double> share(pos.size());
  std::vector<double>& w = skin.weights.jaw;
  for (size_t v = 0; v < pos.size(); ++v)
    share[v] = std::max(smoothstep(-25, -45, pos[v].z), smoothstep(-42, -55, pos[v].y));
  for (int pass = 0; pass < 40; ++pass) {
    std::vector<double> next = w;
    for (size_t v = 0; v < pos.size(); ++v) {
      if (share[v] == 0 || neighbours[v].empty()) continue;
      double mean = 0;
      for (unsigned u : neighbours[v]) mean += w[u];
      mean /= neighbours[v].size();
      next[v] = w[v] + share[v] * (mean - w[v]);
    }
    w.swap(next);
  }
}

// The upper lid closes fully at the margin, less and less up to 9 mm above it; the brow
// stays.
void weighLids(Skin& skin) {
  const auto& pos = skin.mesh.positions;
  for (EyeOpening& eye : skin.eye_openings)
    for (size_t i = 0; i < eye.lid.size(); ++i) {
      const unsigned margin = eye.upper[eye.lid_column[i]];
      float above = std::clamp((pos[eye.lid[i]].y - pos[margin].y) / 9.f, 0.f, 1.f);
      eye.lid_weight.push_back(eye.lid[i] == margin ? 1.f : float(std::pow(std::cos(M_PI / 2 * above), 2)));
    }
}

// The mouth seam's strip (the triangles touching the ring) and band (the strip's outer
// edge, in ring order: running from the right corner over the upper lip).
void findMouthBand(Skin& skin) {
  LipSeam& seam = skin.mouth;
  const auto& tris = skin.mesh.triangles;
  std::vector<bool> onRing(skin.mesh.positions.size(), false);
  for (unsigned v : seam.ring) onRing[v] = true;
  seam.strip.assign(tris.size(), false);
  std::vector<glm::uvec3> strip;
  for (size_t t = 0; t < tris.size(); ++t)
    if (onRing[tris[t].x] || onRing[tris[t].y] || onRing[tris[t].z]) seam.strip[t] = true, strip.push_back(tris[t]);
  seam.band = boundaryLoop(strip, onRing);
  if (seam.band.empty()) throw std::runtime_error("head: the skin around the mouth is not a band");
  const glm::vec3 centre = loopCentre(seam.ring, skin.mesh.positions);
  std::vector<double> s = anglesAround(seam.band, skin.mesh.positions, centre, 0);
  if (s.back() < s.front()) {
    std::reverse(seam.band.begin(), seam.band.end());
    anglesAround(seam.band, skin.mesh.positions, centre, 0);
  }
  seam.band_forward = hasDirectedEdge(offStrip(seam, tris), seam.band[0], seam.band[1]);
}

// Material Skin. The muscles act on the face, fading out from the jaw joints back (the
// sphincter's field has no depth of its own, so it must not reach the back of the head).
void shareMuscles(const Rig& rig, Skin& skin) {
  const auto& pos = skin.mesh.positions;
  skin.mesh.materials.assign(pos.size(), Material::Skin);
  const double jointZ = std::min(rig.jaw.joint_l.z(), rig.jaw.joint_r.z());
  for (unsigned v = 0; v < pos.size(); ++v)
    skin.weights.muscle_share.push_back(smoothstep(jointZ - 20, jointZ + 10, pos[v].z));
}

Skin GridBuilder::build() {
  const int m = options_.mouth_ring_samples;
  Skin skin;
  skin.mouth.samples = m;
  std::vector<RingPoint> ring;  // the mouth ring's targets: the rest lip boundary
  for (int k = 0; k < 4 * (m - 1); ++k) ring.push_back(ringPoint(rig_, k, m, 0));
  const Angles cornerR = anglesAt(ring[0].position), cornerL = anglesAt(ring[2 * (m - 1)].position);
  layOutColumns(cornerR.theta, cornerL.theta);
  layOutRows(0.5 * (cornerR.phi + cornerL.phi));
  addGridVertices();
  openMouth(ring, skin.mouth);
  for (int e = 0; e < 2; ++e) openEye(e, skin.eye_openings[e]);
  addTriangles(skin);
  relax(skin);
  softenJawBehind(skin);
  weighLids(skin);
  orientOutward(skin);
  for (EyeOpening& eye : skin.eye_openings)
    eye.forward = hasDirectedEdge(skin.mesh.triangles, eye.upper[0], eye.upper[1]);
  findMouthBand(skin);
  shareMuscles(rig_, skin);
  computeNormals(skin.mesh);
  return skin;
}

}  // namespace

Skin buildSkin(const HeadShape& shape, const HeadOptions& options, const Rig& rig) {
  if (options.mouth_ring_samples < 3 || options.mouth_ring_samples > 32)
    throw std::runtime_error("head: mouth_ring_samples must be 3..32");
  for (double step : {options.face_row_step_deg, options.back_step_deg})
    if (!(step >= 0.5 && step <= 20)) throw std::runtime_error("head: grid steps must be 0.5..20 degrees");
  return GridBuilder(shape, options, rig).build();
}

}  // namespace phonoscope::face
