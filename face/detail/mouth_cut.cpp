#include "face/detail/mouth_cut.h"

#include "face/detail/topology.h"
#include "face/lips.h"

#include <Eigen/Geometry>
#include <glm/geometric.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace phonoscope::face {

namespace {

constexpr int kLineSamples = 24;  // per lip half, along the inner lip line

Vec3 at(const TriangleMesh& mesh, unsigned v) { return Vec3(mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z); }

Vec3 faceNormal(const TriangleMesh& mesh, const glm::uvec3& t) {
  return (at(mesh, t.y) - at(mesh, t.x)).cross(at(mesh, t.z) - at(mesh, t.x)).normalized();
}

// The rig's inner lip lines (v = 1 of the upper and the lower patches: they meet at rest).
std::vector<Vec3> innerLipLine(const Rig& rig) {
  std::vector<Vec3> out;
  for (int right : {kUpperRight, kLowerRight})
    for (int k = -kLineSamples; k <= kLineSamples; ++k)
      out.push_back(evaluatePatch(rig.lips, rig.lips.control.data(), k < 0 ? right : right + 1,
                                  std::abs(k) / double(kLineSamples), 1.0));
  return out;
}

// The mouth's frame: the right corner and the unit axis to the left one, and its width.
struct MouthAxis {
  Vec3 right, axis;
  double width;
  double along(const Vec3& p) const { return (p - right).dot(axis) / width; }
};

MouthAxis mouthAxis(const Rig& rig) {
  const Vec3 r = rig.lips.control[rig.corner_r], l = rig.lips.control[rig.corner_l];
  return {r, (l - r).normalized(), (l - r).norm()};
}

// The vertices within `reach` of the line.
std::vector<unsigned> nearLine(const TriangleMesh& head, const std::vector<Vec3>& line, double reach) {
  Vec3 lo = line.front(), hi = lo;
  for (const Vec3& p : line) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  lo.array() -= reach, hi.array() += reach;
  std::vector<unsigned> out;
  for (unsigned v = 0; v < head.positions.size(); ++v) {
    const Vec3 p = at(head, v);
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
    for (const Vec3& q : line)
      if ((p - q).squaredNorm() < reach * reach) {
        out.push_back(v);
        break;
      }
  }
  return out;
}

double span(const TriangleMesh& head, const std::vector<unsigned>& vertices, const MouthAxis& mouth) {
  double lo = 1e300, hi = -1e300;
  for (unsigned v : vertices) lo = std::min(lo, mouth.along(at(head, v))), hi = std::max(hi, mouth.along(at(head, v)));
  return vertices.empty() ? 0 : hi - lo;
}

// Candidates with a twin: another vertex within `eps`, facing the other way.
std::vector<unsigned> twins(const TriangleMesh& head, std::vector<unsigned> near, double eps) {
  std::sort(near.begin(), near.end(), [&](unsigned a, unsigned b) { return head.positions[a].x < head.positions[b].x; });
  std::set<unsigned> out;
  for (size_t i = 0; i < near.size(); ++i)
    for (size_t j = i + 1; j < near.size() && head.positions[near[j]].x - head.positions[near[i]].x < eps; ++j) {
      const unsigned a = near[i], b = near[j];
      if ((at(head, a) - at(head, b)).norm() < eps && glm::dot(head.normals[a], head.normals[b]) < 0)
        out.insert(a), out.insert(b);
    }
  return {out.begin(), out.end()};
}

using Edge = std::pair<unsigned, unsigned>;
Edge edge(unsigned a, unsigned b) { return {std::min(a, b), std::max(a, b)}; }

// The triangles on each edge between two candidates.
std::map<Edge, std::vector<unsigned>> edgeTriangles(const TriangleMesh& head, const std::vector<unsigned>& near) {
  std::vector<bool> is(head.positions.size(), false);
  for (unsigned v : near) is[v] = true;
  std::map<Edge, std::vector<unsigned>> out;
  for (unsigned t = 0; t < head.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const unsigned a = head.triangles[t][e], b = head.triangles[t][(e + 1) % 3];
      if (is[a] && is[b]) out[edge(a, b)].push_back(t);
    }
  return out;
}

// The fold edges' connected chain of the largest span.
std::set<Edge> foldChain(const TriangleMesh& head, const std::map<Edge, std::vector<unsigned>>& edges,
                         const MouthAxis& mouth, double fold_cosine) {
  DisjointSets sets(head.positions.size());
  std::set<unsigned> onFolds;
  std::vector<Edge> folds;
  for (const auto& [e, tris] : edges)
    if (tris.size() == 2 && faceNormal(head, head.triangles[tris[0]]).dot(faceNormal(head, head.triangles[tris[1]])) < fold_cosine) {
      folds.push_back(e);
      onFolds.insert({e.first, e.second});
      sets.join(e.first, e.second);
    }
  std::map<unsigned, std::vector<unsigned>> parts;
  for (unsigned v : onFolds) parts[sets.root(v)].push_back(v);
  unsigned best = 0;
  double widest = -1;
  for (const auto& [r, vertices] : parts)
    if (double s = span(head, vertices, mouth); s > widest) widest = s, best = r;
  std::set<Edge> out;
  for (const Edge& e : folds)
    if (sets.root(e.first) == best) out.insert(e);
  return out;
}

// The triangles round `v` below the chain: its fan split by the chain's edges, the part
// of lower mean height; none unless the chain splits the fan in two.
std::vector<unsigned> lowerFan(const TriangleMesh& head, unsigned v, const std::vector<unsigned>& fan,
                               const std::set<Edge>& chain) {
  DisjointSets groups(fan.size());
  for (size_t i = 0; i < fan.size(); ++i)
    for (size_t j = i + 1; j < fan.size(); ++j)
      for (int a = 0; a < 3; ++a) {
        const unsigned w = head.triangles[fan[i]][a];
        const glm::uvec3& o = head.triangles[fan[j]];
        if (w != v && (o.x == w || o.y == w || o.z == w) && !chain.count(edge(v, w))) groups.join(unsigned(j), unsigned(i));
      }
  std::map<unsigned, std::pair<double, int>> height;  // per group: summed centroid height, count
  for (size_t i = 0; i < fan.size(); ++i) {
    const glm::uvec3& t = head.triangles[fan[i]];
    auto& h = height[groups.root(unsigned(i))];
    h.first += head.positions[t.x].y + head.positions[t.y].y + head.positions[t.z].y, ++h.second;
  }
  if (height.size() != 2) return {};
  const unsigned first = height.begin()->first, second = std::next(height.begin())->first;
  const auto mean = [&](unsigned g) { return height[g].first / height[g].second; };
  const unsigned lower = mean(first) < mean(second) ? first : second;
  std::vector<unsigned> out;
  for (size_t i = 0; i < fan.size(); ++i)
    if (groups.root(unsigned(i)) == lower) out.push_back(fan[i]);
  return out;
}

// The cut along a fold chain: its vertices of two chain edges, and their lower fans.
MouthCut foldCut(const TriangleMesh& head, const std::set<Edge>& chain) {
  std::map<unsigned, int> degree;
  for (const Edge& e : chain) ++degree[e.first], ++degree[e.second];
  std::map<unsigned, std::vector<unsigned>> fans;
  for (unsigned t = 0; t < head.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (auto it = degree.find(head.triangles[t][k]); it != degree.end() && it->second == 2) fans[it->first].push_back(t);
  MouthCut cut;
  std::set<unsigned> triangles;
  for (const auto& [v, fan] : fans) {
    const std::vector<unsigned> lower = lowerFan(head, v, fan, chain);
    if (lower.empty()) continue;
    cut.vertices.push_back(v);
    triangles.insert(lower.begin(), lower.end());
  }
  cut.triangles.assign(triangles.begin(), triangles.end());
  return cut;
}

constexpr double kBehind_mm = 1;  // a point of the mouth's inside lies at least this behind the line

// Whether the ray from `origin` toward the front (+z) meets triangle t (Moller-Trumbore).
bool hitsForward(const TriangleMesh& mesh, const glm::uvec3& t, const Vec3& origin) {
  const Vec3 a = at(mesh, t.x), e1 = at(mesh, t.y) - a, e2 = at(mesh, t.z) - a, dir(0, 0, 1);
  const Vec3 p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-12) return false;
  const Vec3 s = origin - a;
  const double u = s.dot(p) / det, edge = 1e-6;  // a ray along an edge (the lips' contact) meets it
  if (u < -edge || u > 1 + edge) return false;
  const Vec3 q = s.cross(e1);
  const double v = dir.dot(q) / det;
  return v >= -edge && u + v <= 1 + edge && e2.dot(q) / det > 1e-6;
}

}  // namespace

ContactLine findContactLine(const TriangleMesh& head, const Rig& rig, const ContactLineOptions& options) {
  const MouthAxis mouth = mouthAxis(rig);
  const std::vector<unsigned> near = nearLine(head, innerLipLine(rig), options.reach * mouth.width);
  ContactLine line;
  const std::map<Edge, std::vector<unsigned>> edges = edgeTriangles(head, near);
  for (const auto& [e, tris] : edges)
    if (tris.size() == 1) return line;  // an open slit
  if (std::vector<unsigned> twin = twins(head, near, options.twin * mouth.width);
      span(head, twin, mouth) >= options.min_span) {
    line.vertices = std::move(twin);
    return line;
  }
  const std::set<Edge> chain = foldChain(head, edges, mouth, options.fold_cosine);
  std::set<unsigned> on;
  for (const Edge& e : chain) on.insert(e.first), on.insert(e.second);
  if (span(head, {on.begin(), on.end()}, mouth) < options.min_span) return line;
  line.vertices.assign(on.begin(), on.end());
  line.cut = foldCut(head, chain);
  return line;
}

std::vector<unsigned> mouthInterior(const TriangleMesh& head, const Rig& rig, const ContactLine& line) {
  if (line.vertices.empty()) return {};
  const MouthAxis mouth = mouthAxis(rig);
  auto depthOfLine = [&](double x) {  // at the line vertex nearest in x
    unsigned best = line.vertices.front();
    for (unsigned v : line.vertices)
      if (std::abs(head.positions[v].x - x) < std::abs(head.positions[best].x - x)) best = v;
    return head.positions[best];
  };
  const double lo_x = std::min(mouth.right.x(), mouth.right.x() + mouth.axis.x() * mouth.width);
  const double hi_x = std::max(mouth.right.x(), mouth.right.x() + mouth.axis.x() * mouth.width);
  auto inBox = [&](const glm::vec3& p, double margin) {
    const glm::vec3 on = depthOfLine(p.x);
    return p.x > lo_x - margin && p.x < hi_x + margin && p.y < on.y + 0.4 * mouth.width + margin &&
           p.y > on.y - 0.5 * mouth.width - margin;
  };
  std::vector<glm::uvec3> front;  // the triangles that may hide a point of the box
  for (const glm::uvec3& t : head.triangles)
    if (inBox(head.positions[t.x], 5) || inBox(head.positions[t.y], 5) || inBox(head.positions[t.z], 5)) front.push_back(t);
  std::vector<unsigned> out;
  for (unsigned v = 0; v < head.positions.size(); ++v) {
    const glm::vec3& p = head.positions[v];
    if (!inBox(p, 0) || p.z > depthOfLine(p.x).z - kBehind_mm) continue;
    for (const glm::uvec3& t : front)
      if (t.x != v && t.y != v && t.z != v && hitsForward(head, t, at(head, v))) {
        out.push_back(v);
        break;
      }
  }
  return out;
}

void cutMouth(TriangleMesh& mesh, const MouthCut& cut) {
  const unsigned n = unsigned(mesh.positions.size());
  std::map<unsigned, unsigned> copy;
  for (unsigned v : cut.vertices) {
    if (v >= n || copy.count(v)) throw std::invalid_argument("a cut vertex is out of the mesh or repeated");
    copy[v] = n + unsigned(copy.size());
  }
  for (unsigned t : cut.triangles)
    if (t >= mesh.triangles.size()) throw std::invalid_argument("a cut triangle is out of the mesh");
  const bool normals = mesh.normals.size() == n, materials = mesh.materials.size() == n,
             colours = mesh.vertex_colours.size() == n, tints = mesh.skin_tints.size() == n;
  for (unsigned v : cut.vertices) {
    mesh.positions.push_back(mesh.positions[v]);
    if (normals) mesh.normals.push_back(mesh.normals[v]);
    if (materials) mesh.materials.push_back(mesh.materials[v]);
    if (colours) mesh.vertex_colours.push_back(mesh.vertex_colours[v]);
    if (tints) mesh.skin_tints.push_back(mesh.skin_tints[v]);
  }
  for (unsigned t : cut.triangles)
    for (int k = 0; k < 3; ++k)
      if (auto it = copy.find(mesh.triangles[t][k]); it != copy.end()) mesh.triangles[t][k] = it->second;
}

}  // namespace phonoscope::face
