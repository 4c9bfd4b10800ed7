#include "mesh_checks.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace phonoscope::face::test {

EdgeCounts countEdges(const std::vector<glm::uvec3>& triangles) {
  std::map<std::pair<unsigned, unsigned>, int> undirected, directed;
  EdgeCounts c;
  for (const auto& t : triangles) {
    if (t.x == t.y || t.y == t.z || t.x == t.z) ++c.degenerate;
    for (int e = 0; e < 3; ++e) {
      unsigned a = t[e], b = t[(e + 1) % 3];
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [edge, n] : undirected) {
    if (n == 1) ++c.boundary;
    if (n > 2) ++c.non_manifold;
  }
  for (const auto& [edge, n] : directed)
    if (n > 1) ++c.repeated_directed;
  return c;
}

namespace {

using D = glm::dvec3;

// Whether segment p-q properly crosses triangle t: its ends strictly on both sides of the
// plane and the crossing point strictly inside.
bool segmentCrosses(const D& p, const D& q, const D t[3], double tol) {
  D n = glm::cross(t[1] - t[0], t[2] - t[0]);
  double len = glm::length(n);
  if (len < 1e-12) return false;
  n /= len;
  double dp = glm::dot(p - t[0], n), dq = glm::dot(q - t[0], n);
  if (!((dp > tol && dq < -tol) || (dp < -tol && dq > tol))) return false;
  D x = p + (q - p) * (dp / (dp - dq));
  for (int e = 0; e < 3; ++e) {
    D edge = t[(e + 1) % 3] - t[e];
    D inward = glm::normalize(glm::cross(n, edge));
    if (glm::dot(x - t[e], inward) < tol) return false;
  }
  return true;
}

}  // namespace

bool trianglesIntersect(const glm::vec3 a[3], const glm::vec3 b[3], double tol) {
  D A[3] = {D(a[0]), D(a[1]), D(a[2])}, B[3] = {D(b[0]), D(b[1]), D(b[2])};
  for (int e = 0; e < 3; ++e) {
    if (segmentCrosses(A[e], A[(e + 1) % 3], B, tol)) return true;
    if (segmentCrosses(B[e], B[(e + 1) % 3], A, tol)) return true;
  }
  return false;
}

std::vector<std::pair<size_t, size_t>> intersections(const TriangleMesh& mesh,
                                                     const std::vector<size_t>& first,
                                                     const std::vector<size_t>& second) {
  auto box = [&](size_t t, glm::vec3& lo, glm::vec3& hi) {
    const auto& tri = mesh.triangles[t];
    lo = hi = mesh.positions[tri.x];
    for (int k = 1; k < 3; ++k) lo = glm::min(lo, mesh.positions[tri[k]]), hi = glm::max(hi, mesh.positions[tri[k]]);
  };
  // Only the second set's triangles that reach the first set's bounds.
  glm::vec3 lo1(1e30f), hi1(-1e30f);
  for (size_t i : first) {
    glm::vec3 lo, hi;
    box(i, lo, hi);
    lo1 = glm::min(lo1, lo), hi1 = glm::max(hi1, hi);
  }
  std::vector<size_t> near;
  for (size_t j : second) {
    glm::vec3 lo, hi;
    box(j, lo, hi);
    if (!glm::any(glm::lessThan(hi, lo1)) && !glm::any(glm::lessThan(hi1, lo))) near.push_back(j);
  }
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t i : first) {
    glm::vec3 lo, hi;
    box(i, lo, hi);
    const auto& ti = mesh.triangles[i];
    glm::vec3 a[3] = {mesh.positions[ti.x], mesh.positions[ti.y], mesh.positions[ti.z]};
    for (size_t j : near) {
      glm::vec3 lo2, hi2;
      box(j, lo2, hi2);
      if (glm::any(glm::lessThan(hi, lo2)) || glm::any(glm::lessThan(hi2, lo))) continue;
      const auto& tj = mesh.triangles[j];
      bool shares = false;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) shares |= ti[p] == tj[q];
      if (shares) continue;
      glm::vec3 b[3] = {mesh.positions[tj.x], mesh.positions[tj.y], mesh.positions[tj.z]};
      if (trianglesIntersect(a, b)) out.emplace_back(i, j);
    }
  }
  return out;
}

std::optional<Material> firstHit(const TriangleMesh& mesh, const glm::vec3& origin, const glm::vec3& dir) {
  double best = 1e30;
  std::optional<Material> hit;
  const D o(origin), d(glm::normalize(D(dir)));
  for (const auto& t : mesh.triangles) {
    // Moller-Trumbore.
    D a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    D e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12) continue;
    D s = o - a;
    double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    D q = glm::cross(s, e1);
    double v = glm::dot(d, q) / det;
    if (v < 0 || u + v > 1) continue;
    double dist = glm::dot(e2, q) / det;
    if (dist > 0 && dist < best) {
      best = dist;
      // The material of the nearest corner.
      double w[3] = {1 - u - v, u, v};
      int k = static_cast<int>(std::max_element(w, w + 3) - w);
      hit = mesh.materials[t[k]];
    }
  }
  return hit;
}

Pose randomMouthPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> tension(0, 1);
  Pose pose;
  for (const auto& name : mouthParameters()) pose[name] = tension(rng);
  return pose;
}

std::vector<size_t> trianglesOf(const PosedFace::Part& part) {
  std::vector<size_t> out;
  for (size_t t = part.first_triangle; t < part.end_triangle; ++t) out.push_back(t);
  return out;
}

size_t lipSkinCrossings(const FaceModel& model, const Pose& pose, int lip_samples) {
  PoseOptions options;
  options.lip_samples = lip_samples;
  PosedFace posed = poseFace(model, pose, options);
  const auto& mesh = posed.mesh;
  glm::vec3 centre(0.f);
  for (unsigned v = posed.lips.first_vertex; v < posed.lips.end_vertex; ++v)
    centre += mesh.positions[v] / float(posed.lips.end_vertex - posed.lips.first_vertex);
  std::vector<size_t> around = trianglesOf(posed.seam);
  for (size_t t : trianglesOf(posed.skin))
    if (glm::length(mesh.positions[mesh.triangles[t].x] - centre) < 45) around.push_back(t);
  return intersections(mesh, trianglesOf(posed.lips), around).size();
}

size_t innerPartCrossings(const FaceModel& model, const Pose& pose) {
  PosedFace posed = poseFace(model, pose);
  std::vector<size_t> outer = trianglesOf(posed.skin), lips = trianglesOf(posed.lips);
  outer.insert(outer.end(), lips.begin(), lips.end());
  std::vector<size_t> cavity = trianglesOf(posed.cavity), teeth = trianglesOf(posed.upper_teeth);
  const std::vector<size_t> lower = trianglesOf(posed.lower_teeth);
  const size_t arches = intersections(posed.mesh, teeth, lower).size();
  teeth.insert(teeth.end(), lower.begin(), lower.end());
  return intersections(posed.mesh, cavity, outer).size() + intersections(posed.mesh, teeth, outer).size() +
         intersections(posed.mesh, teeth, cavity).size() + arches;
}

std::map<Material, int> mouthView(const FaceModel& model, const Pose& pose) {
  TriangleMesh mesh = poseMesh(model, pose);
  const Vec3 l = model.rig.lips.control[model.rig.corner_l], r = model.rig.lips.control[model.rig.corner_r];
  std::map<Material, int> seen;
  for (double x = r.x() + 3; x <= l.x() - 3; x += 2)
    for (double y = -20; y <= 10; y += 2)
      if (auto m = firstHit(mesh, glm::vec3(x, y + 0.5 * (l.y() + r.y()), 200), glm::vec3(0, 0, -1))) ++seen[*m];
  return seen;
}

double distanceToSurface(const TriangleMesh& mesh, const glm::vec3& point, size_t first, size_t end) {
  const D p(point);
  double best = 1e30;
  for (size_t t = first; t < end; ++t) {
    const auto& tri = mesh.triangles[t];
    D a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
    D n = glm::cross(b - a, c - a);
    double len = glm::length(n);
    if (len < 1e-12) continue;
    n /= len;
    D q = p - n * glm::dot(p - a, n);  // on the plane
    bool inside = true;
    const D v[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) inside &= glm::dot(glm::cross(v[(e + 1) % 3] - v[e], q - v[e]), n) >= 0;
    if (inside) {
      best = std::min(best, std::abs(glm::dot(p - a, n)));
      continue;
    }
    for (int e = 0; e < 3; ++e) {  // nearest point on each edge
      D ab = v[(e + 1) % 3] - v[e];
      double s = std::clamp(glm::dot(p - v[e], ab) / glm::dot(ab, ab), 0.0, 1.0);
      best = std::min(best, glm::length(p - (v[e] + s * ab)));
    }
  }
  return best;
}

}  // namespace phonoscope::face::test
