#include "face/head.h"

#include "face/deformer.h"
#include "face/stitch.h"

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

double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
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
// corners ~32 apart, the outer corner a little higher), kept to 26.5 x 9 so the margins
// can hug an eyeball of radius 12.
struct Almond {
  V centre;
  double side;  // +1 left eye (+x), -1 right
  V margin(double t, bool upper) const {
    const double inner = -13.5, outer = 13, inner_y = -0.5, outer_y = 1.5;
    double dx = inner + t * (outer - inner);
    double dy = inner_y + t * (outer_y - inner_y);
    if (upper) dy += 4.0 * std::pow(std::sin(M_PI * std::pow(t, 0.85)), 0.9);
    else dy -= 5.0 * std::pow(std::sin(M_PI * std::pow(t, 1.15)), 0.9);
    const double ax = 14.0, r = 12.6;  // the margin hugs the eyeball (radius 12)
    double dz = r * std::sqrt(std::max(1 - (dx / ax) * (dx / ax) - (dy / r) * (dy / r), 0.0));
    return centre + V{side * dx, dy, dz};
  }
};

struct Slit {
  int row, first, last;  // grid row and columns (first < last) of the slit's end vertices
};

class GridBuilder {
 public:
  GridBuilder(const HeadShape& shape, const HeadOptions& options, const Rig& rig)
      : shape_(shape), options_(options), rig_(rig), origin_(shape.rayOrigin()) {}

  Skin build();

 private:
  Angles anglesAt(const V& p) const { return anglesOf(p - origin_); }
  void layOutColumns(double theta_r, double theta_l);
  void layOutRows(double phi_mouth);
  int nearestColumn(double theta) const;
  int nearestRow(double phi) const;
  unsigned vertex(int r, int c, bool below) const;
  void addTriangles(Skin& skin) const;
  void relax(Skin& skin, const std::vector<std::pair<int, int>>& windows_lo,
             const std::vector<std::pair<int, int>>& windows_hi);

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

// Harmonic fill (uniform Laplacian over the mesh's edges) of the pinned vertices' offsets
// into windows of the grid around them; zero at the windows' edges. Columns of `values`:
// theta, phi, radius, jaw weight, protrusion weight offsets.
void GridBuilder::relax(Skin& skin, const std::vector<std::pair<int, int>>& lo,
                        const std::vector<std::pair<int, int>>& hi) {
  const int n = static_cast<int>(param_.size());
  std::vector<int> unknown(n, -1);
  int count = 0;
  for (int v = 0; v < n; ++v) {
    if (pinned_[v]) continue;
    for (size_t w = 0; w < lo.size(); ++w)
      if (vrow_[v] >= lo[w].first && vrow_[v] <= hi[w].first && vcol_[v] >= lo[w].second &&
          vcol_[v] <= hi[w].second) {
        unknown[v] = count++;
        break;
      }
  }
  std::vector<std::vector<int>> neighbours(n);
  for (const auto& t : skin.mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      int a = t[e], b = t[(e + 1) % 3];
      neighbours[a].push_back(b), neighbours[b].push_back(a);
    }
  for (auto& nb : neighbours) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  // Offsets at the pins.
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
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 5);
  for (int v = 0; v < n; ++v) {
    if (unknown[v] < 0) continue;
    entries.emplace_back(unknown[v], unknown[v], double(neighbours[v].size()));
    for (int w : neighbours[v]) {
      if (unknown[w] >= 0) entries.emplace_back(unknown[v], unknown[w], -1.0);
      else if (pinned_[w]) rhs.row(unknown[v]) += pin.row(w);
    }
  }
  Eigen::SparseMatrix<double> laplacian(count, count);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success) throw std::runtime_error("head: grid relaxation failed");
  Eigen::MatrixXd offsets = solver.solve(rhs);

  skin.jaw_weight.resize(n);
  skin.protrusion_weight.resize(n);
  auto& pos = skin.mesh.positions;
  pos.resize(n);
  for (int v = 0; v < n; ++v) {
    if (pinned_[v]) {
      pos[v] = glm::vec3(target_[v].x(), target_[v].y(), target_[v].z());
      skin.jaw_weight[v] = jaw_target_[v];
      skin.protrusion_weight[v] = protrusion_target_[v];
      continue;
    }
    Eigen::RowVectorXd off = unknown[v] >= 0 ? Eigen::RowVectorXd(offsets.row(unknown[v]))
                                             : Eigen::RowVectorXd::Zero(5);
    V d = directionOf(param_[v].theta + off[0], param_[v].phi + off[1]);
    V p = origin_ + (shape_.outermostHit(origin_, d, 300) + off[2]) * d;
    // The lids never dip into the eyeball (the margins hug it at 12.6 mm).
    for (const char* eye : {"eye_l", "eye_r"}) {
      const V& c = shape_.landmarks().at(eye);
      const double clearance = shape_.eyeRadius() + 0.45;
      if ((p - c).norm() < clearance) p = c + (p - c).normalized() * clearance;
    }
    pos[v] = glm::vec3(p.x(), p.y(), p.z());
    skin.jaw_weight[v] = std::clamp(jawWeight(rig_, p) + off[3], 0.0, 1.0);
    skin.protrusion_weight[v] = std::clamp(protrusionWeight(rig_, p) + off[4], 0.0, 1.0);
  }
}

// Softens the jaw's hold where the lower face meets the neck and the ear (behind the cheek
// and under the jaw): the weights there diffuse over the skin for a few centimetres, so
// opening the jaw stretches that skin instead of folding it. The face in front keeps the
// rig's weights (jawWeight and the lips' at the ring).
void softenJawBehind(Skin& skin) {
  const auto& pos = skin.mesh.positions;
  std::vector<std::vector<unsigned>> neighbours(pos.size());
  for (const auto& t : skin.mesh.triangles)
    for (int e = 0; e < 3; ++e) neighbours[t[e]].push_back(t[(e + 1) % 3]), neighbours[t[(e + 1) % 3]].push_back(t[e]);
  std::vector<double> share(pos.size());
  std::vector<double>& w = skin.jaw_weight;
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

// The skin's edge around the mouth once the triangles touching the ring are taken away:
// the removed strip's outer edges, chained in their winding, then put in ring order.
void findMouthBand(Skin& skin) {
  const auto& tris = skin.mesh.triangles;
  std::vector<bool> onRing(skin.mesh.positions.size(), false);
  for (unsigned v : skin.mouth_ring) onRing[v] = true;
  skin.ring_triangle.assign(tris.size(), false);
  std::map<std::pair<unsigned, unsigned>, int> uses;
  std::vector<std::pair<unsigned, unsigned>> edges;
  for (size_t t = 0; t < tris.size(); ++t) {
    if (!onRing[tris[t].x] && !onRing[tris[t].y] && !onRing[tris[t].z]) continue;
    skin.ring_triangle[t] = true;
    for (int e = 0; e < 3; ++e) {
      unsigned a = tris[t][e], b = tris[t][(e + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
      if (!onRing[a] && !onRing[b]) edges.emplace_back(a, b);
    }
  }
  std::map<unsigned, unsigned> next;
  for (auto [a, b] : edges)
    if (uses[{std::min(a, b), std::max(a, b)}] == 1) next[a] = b;
  std::vector<unsigned>& band = skin.mouth_band;
  band = {next.begin()->first};
  while (band.size() <= next.size()) {
    auto it = next.find(band.back());
    if (it == next.end()) throw std::runtime_error("head: the skin around the mouth is not a band");
    if (it->second == band.front()) break;
    band.push_back(it->second);
  }
  if (band.size() != next.size()) throw std::runtime_error("head: the skin around the mouth is not a band");
  glm::vec3 centre(0.f);
  for (unsigned v : skin.mouth_ring) centre += skin.mesh.positions[v] / float(skin.mouth_ring.size());
  std::vector<double> s = anglesAround(band, skin.mesh.positions, centre, 0);
  if (s.back() < s.front()) {
    std::reverse(band.begin(), band.end());
    anglesAround(band, skin.mesh.positions, centre, 0);
  }
  std::vector<glm::uvec3> kept;
  for (size_t t = 0; t < tris.size(); ++t)
    if (!skin.ring_triangle[t]) kept.push_back(tris[t]);
  skin.band_forward = hasDirectedEdge(kept, band[0], band[1]);
}

Skin GridBuilder::build() {
  const int m = options_.mouth_ring_samples;
  Skin skin;
  skin.ring_samples = m;
  // Mouth ring targets: the rest lip boundary.
  const int ringCount = 4 * (m - 1);
  std::vector<V> ring(ringCount);
  std::vector<double> ringJaw(ringCount), ringProtrusion(ringCount);
  for (int k = 0; k < ringCount; ++k) {
    ring[k].setZero();
    for (auto [index, w] : ringBlend(rig_.lips, k, m, 0)) {
      ring[k] += w * rig_.lips.control[index];
      ringJaw[k] += w * rig_.lip_jaw_weight[index];
      ringProtrusion[k] += w * rig_.lip_protrusion_weight[index];
    }
  }
  const Angles cornerR = anglesAt(ring[0]), cornerL = anglesAt(ring[2 * (m - 1)]);
  layOutColumns(cornerR.theta, cornerL.theta);
  layOutRows(0.5 * (cornerR.phi + cornerL.phi));
  const int columns = static_cast<int>(theta_.size()), rows = static_cast<int>(phi_.size());

  // Vertices: poles, then the grid rows.
  auto addVertex = [&](int r, int c) {
    param_.push_back({theta_[c], phi_[r]});
    vrow_.push_back(r), vcol_.push_back(c);
    pinned_.push_back(false);
    target_.emplace_back(V::Zero());
    jaw_target_.push_back(0), protrusion_target_.push_back(0);
    return static_cast<unsigned>(param_.size() - 1);
  };
  id_.assign(rows, std::vector<unsigned>(columns));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      id_[r][c] = (r == 0 || r + 1 == rows) && c > 0 ? id_[r][0] : addVertex(r, c);

  auto pin = [&](unsigned v, const V& at, double jaw, double protrusion) {
    pinned_[v] = true;
    target_[v] = at;
    jaw_target_[v] = jaw;
    protrusion_target_[v] = protrusion;
  };
  auto openSlit = [&](const Slit& s) {
    for (int c = s.first + 1; c < s.last; ++c) below_[{s.row, c}] = addVertex(s.row, c);
  };

  // The mouth slit: upper copies on the upper lip boundary, lower copies on the lower.
  const int mouthRow = nearestRow(0.5 * (cornerR.phi + cornerL.phi));
  const int first = nearestColumn(cornerR.theta);
  const Slit mouth{mouthRow, first, first + 2 * (m - 1)};
  openSlit(mouth);
  for (int j = 0; j <= 2 * (m - 1); ++j) {
    unsigned up = vertex(mouthRow, first + j, false);
    pin(up, ring[j], ringJaw[j], ringProtrusion[j]);
    skin.mouth_ring.push_back(up);
  }
  for (int j = 2 * (m - 1) - 1; j >= 1; --j) {
    int k = 4 * (m - 1) - j;
    unsigned down = vertex(mouthRow, first + j, true);
    pin(down, ring[k], ringJaw[k], ringProtrusion[k]);
    skin.mouth_ring.push_back(down);
  }

  // The eye slits: margins on the eyeball, inner to outer canthus.
  std::vector<std::pair<int, int>> lo = {{mouthRow - 9, mouth.first - 8}},
                                   hi = {{mouthRow + 9, mouth.last + 8}};
  const char* names[2] = {"eye_l", "eye_r"};
  for (int e = 0; e < 2; ++e) {
    Almond almond{shape_.landmarks().at(names[e]), e == 0 ? 1.0 : -1.0};
    Angles in = anglesAt(almond.margin(0, true)), out = anglesAt(almond.margin(1, true));
    int cIn = nearestColumn(in.theta), cOut = nearestColumn(out.theta);
    int row = nearestRow(0.5 * (in.phi + out.phi));
    Slit slit{row, std::min(cIn, cOut), std::max(cIn, cOut)};
    openSlit(slit);
    EyeOpening& eye = skin.eyes[e];
    eye.centre = almond.centre;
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
    lo.push_back({row - 7, slit.first - 5});
    hi.push_back({row + 7, slit.last + 5});
  }

  addTriangles(skin);
  relax(skin, lo, hi);
  softenJawBehind(skin);
  // The upper lid closes fully at the margin, less and less up to 9 mm above it; the brow
  // stays.
  for (EyeOpening& eye : skin.eyes)
    for (size_t i = 0; i < eye.lid.size(); ++i) {
      const unsigned margin = eye.upper[eye.lid_column[i]];
      float above = std::clamp((skin.mesh.positions[eye.lid[i]].y - skin.mesh.positions[margin].y) / 9.f, 0.f, 1.f);
      eye.lid_weight.push_back(eye.lid[i] == margin ? 1.f : float(std::pow(std::cos(M_PI / 2 * above), 2)));
    }
  // Outward winding (away from the ray origin).
  const auto& pos = skin.mesh.positions;
  const glm::uvec3 probe = skin.mesh.triangles[skin.mesh.triangles.size() / 2];
  glm::vec3 o(origin_.x(), origin_.y(), origin_.z());
  glm::vec3 n = glm::cross(pos[probe.y] - pos[probe.x], pos[probe.z] - pos[probe.x]);
  if (glm::dot(n, pos[probe.x] - o) < 0)
    for (auto& t : skin.mesh.triangles) std::swap(t.y, t.z);
  skin.ring_forward = hasDirectedEdge(skin.mesh.triangles, skin.mouth_ring[0], skin.mouth_ring[1]);
  for (EyeOpening& eye : skin.eyes)
    eye.forward = hasDirectedEdge(skin.mesh.triangles, eye.upper[0], eye.upper[1]);
  findMouthBand(skin);

  // Material Skin. The muscles act on the face, fading out from the jaw joints back (the
  // sphincter's field has no depth of its own, so it must not reach the back of the head).
  skin.mesh.materials.assign(pos.size(), Material::Skin);
  const double jointZ = std::min(rig_.jaw.joint_l.z(), rig_.jaw.joint_r.z());
  for (unsigned v = 0; v < pos.size(); ++v) {
    skin.muscle_share.push_back(smoothstep(jointZ - 20, jointZ + 10, pos[v].z));
    if (skin.muscle_share.back() > 0) skin.muscled.push_back(v);
  }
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
