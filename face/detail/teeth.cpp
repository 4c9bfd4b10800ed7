#include "face/detail/teeth.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phonoscope::face {

namespace {

// One side's teeth from the midline back (mm): width along the arch, crown height, depth.
struct ToothSize {
  double width, height, depth;
};
const ToothSize kUpper[7] = {{8.5, 10, 6.5}, {6.5, 9, 6},  {7.5, 10, 7.5}, {7, 8, 9},
                             {6.5, 7.5, 9},  {10, 7, 10.5}, {9, 6.5, 10}};
const ToothSize kLower[7] = {{5.5, 9, 6}, {6, 9, 6},      {7, 10, 7}, {7, 8, 8},
                             {7, 8, 8},   {11, 7.5, 10.5}, {10.5, 7, 10}};

// The arch's front (labial) curve: a quarter ellipse from the midline, then straight back.
// The front teeth can be lifted and set back (inward) from it (the lower incisors' and
// canines' overbite behind the upper): by `front_lift` and `front_setback` (mm) over the
// first `front_length` of arc from the midline, fading to none (a half cosine) over the
// next `fade_length`.
struct Arch {
  double half_width, depth, front_z, edge_y, mid_x, scale, side;
  double front_lift = 0, front_setback = 0, front_length = 0, fade_length = 1;
  glm::dvec3 at(double t) const {
    double x = t < M_PI / 2 ? half_width * std::sin(t) : half_width + 0.15 * (t - M_PI / 2) * depth;
    double z = t < M_PI / 2 ? -depth * (1 - std::cos(t)) : -depth - (t - M_PI / 2) * depth;
    return {mid_x + side * scale * x, edge_y + 1.2 * (1 - std::cos(std::min(t, M_PI / 2))), front_z + z};
  }
  // The parameter at arc length s from the midline.
  double atLength(double s) const {
    double t = 0, length = 0;
    const double dt = 0.002;
    while (length < s) {
      length += glm::length(at(t + dt) - at(t));
      t += dt;
    }
    return t;
  }
};

// How finely a crown is tessellated: around its axis and in rings from edge to root. The
// incisors and canines show between the lips; the premolars and molars lie deep in the
// mouth's shade, seen only with the jaw wide open, and take a coarser mesh.
struct ToothMesh {
  int around, rings;
};
constexpr ToothMesh kFrontTooth{8, 5}, kBackTooth{6, 3};
constexpr int kFrontTeeth = 3;  // per side: central and lateral incisors, canine
constexpr int kGumTeeth = 4;    // the gum runs over these per side (to the first premolar)

// A rounded block (superellipsoid, exponent 0.35) about `centre` in the frame (along,
// up, out); `upper` teeth grow up from their edge, lower teeth down. Incisal edges thinner.
void addTooth(const glm::dvec3& centre, const glm::dvec3& along, const glm::dvec3& out, const ToothSize& size,
              double half_width, bool upper, const ToothMesh& tessellation, TriangleMesh& mesh) {
  const int around = tessellation.around, rings = tessellation.rings;
  const glm::dvec3 up(0, 1, 0);
  auto shape = [](double c) { return std::copysign(std::pow(std::abs(c), 0.35), c); };
  const unsigned base = static_cast<unsigned>(mesh.positions.size());
  auto add = [&](double polar, double azimuth) {
    double y = std::cos(polar), r = std::sin(polar);
    double a = shape(r * std::cos(azimuth)), c = shape(r * std::sin(azimuth)), b = shape(y);
    double edge = upper ? (1 - b) / 2 : (1 + b) / 2;  // 1 at the biting edge
    double depth = size.depth / 2 * (1 - 0.4 * edge * edge);
    glm::dvec3 p = centre + along * (a * half_width) + up * (b * size.height / 2) + out * (c * depth);
    mesh.positions.emplace_back(p);
    mesh.materials.push_back(Material::Teeth);
  };
  add(0, 0);
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < around; ++k) add(M_PI * r / (rings + 1), 2 * M_PI * k / around);
  add(M_PI, 0);
  auto at = [&](int r, int k) { return base + 1 + unsigned((r - 1) * around + (k % around)); };
  const unsigned top = base, bottom = base + 1 + rings * around;
  std::vector<glm::uvec3> tris;
  for (int k = 0; k < around; ++k) {
    tris.emplace_back(top, at(1, k + 1), at(1, k));
    for (int r = 1; r < rings; ++r) {
      tris.emplace_back(at(r, k), at(r, k + 1), at(r + 1, k + 1));
      tris.emplace_back(at(r, k), at(r + 1, k + 1), at(r + 1, k));
    }
    tris.emplace_back(at(rings, k), at(rings, k + 1), bottom);
  }
  // Outward winding, judged on the block's side band.
  glm::vec3 c(centre);
  const glm::uvec3& t = tris[around + 1];
  glm::vec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
  if (glm::dot(n, mesh.positions[t.x] - c) < 0)
    for (auto& tri : tris) std::swap(tri.y, tri.z);
  mesh.triangles.insert(mesh.triangles.end(), tris.begin(), tris.end());
}

// The gum along the arch: a closed tube over the front crowns' roots (where it can show),
// its section running from the labial margin (scalloped: highest over a crown's middle, the
// papilla reaching toward the edge between crowns) over the crest to the lingual margin and
// back through the roots; capped at both ends.
struct GumSample {
  glm::dvec3 labial, out;  // the arch's front point at the edge, outward along the ground
  double height, depth;    // the crown's
  bool middle;             // over a crown's middle (else between two crowns)
};

void addGum(const std::vector<GumSample>& samples, bool upper, TriangleMesh& mesh) {
  const glm::dvec3 up(0, upper ? 1 : -1, 0);
  const unsigned base = static_cast<unsigned>(mesh.positions.size());
  for (const GumSample& s : samples) {
    const double margin = s.height * (s.middle ? 0.62 : 0.48);
    const glm::dvec3 section[] = {s.labial + s.out * 0.15 + up * margin, s.labial + s.out * 0.1 + up * (0.85 * s.height),
                                  s.labial - s.out * (0.5 * s.depth) + up * (0.95 * s.height),
                                  s.labial - s.out * (s.depth - 0.5) + up * (0.6 * s.height)};
    for (const glm::dvec3& p : section) {
      mesh.positions.emplace_back(p);
      mesh.materials.push_back(Material::Gum);
    }
  }
  auto at = [&](size_t k, unsigned j) { return base + unsigned(4 * k) + j % 4; };
  for (size_t k = 0; k + 1 < samples.size(); ++k)
    for (unsigned j = 0; j < 4; ++j) {
      mesh.triangles.emplace_back(at(k, j), at(k + 1, j), at(k + 1, j + 1));
      mesh.triangles.emplace_back(at(k, j), at(k + 1, j + 1), at(k, j + 1));
    }
  const size_t last = samples.size() - 1;
  mesh.triangles.emplace_back(at(0, 0), at(0, 1), at(0, 2)), mesh.triangles.emplace_back(at(0, 0), at(0, 2), at(0, 3));
  mesh.triangles.emplace_back(at(last, 0), at(last, 3), at(last, 2));
  mesh.triangles.emplace_back(at(last, 0), at(last, 2), at(last, 1));
}

// The arch's front point at arc length s, its direction along the arch and outward (level).
struct ArchFrame {
  glm::dvec3 point, along, out;
};
ArchFrame frameAt(const Arch& a, double s) {
  const double t = a.atLength(s);
  glm::dvec3 along = a.at(t + 0.01) - a.at(t - 0.01);
  along.y = 0;
  along = glm::normalize(along);
  const double u = std::clamp((s - a.front_length) / a.fade_length, 0.0, 1.0);
  const double front = 0.5 * (1 + std::cos(M_PI * u));
  const glm::dvec3 out = glm::normalize(glm::cross(along, glm::dvec3(0, 1, 0))) * a.side;
  return {a.at(t) + front * (glm::dvec3(0, a.front_lift, 0) - a.front_setback * out), along, out};
}

// Each side's crowns along the arch from the midline, and the gum over their roots.
TriangleMesh arch(const Arch& shape, const ToothSize (&sizes)[7], bool upper) {
  TriangleMesh mesh;
  const double gap = 0.35;
  std::vector<GumSample> gum;  // from the right side's back to the left side's
  for (double side : {-1.0, 1.0}) {
    Arch a = shape;
    a.side = side;
    std::vector<GumSample> half;
    double s = 0;
    for (int k = 0; k < 7; ++k) {
      const ToothSize& size = sizes[k];
      const double w = size.width * shape.scale;
      const ArchFrame f = frameAt(a, s + w / 2);
      const glm::dvec3 centre = f.point - f.out * (size.depth / 2) +
                                glm::dvec3(0, upper ? size.height / 2 : -size.height / 2, 0);
      addTooth(centre, f.along, f.out, size, w / 2 - gap / 2, upper, k < kFrontTeeth ? kFrontTooth : kBackTooth, mesh);
      if (k < kGumTeeth) {
        const ArchFrame start = frameAt(a, s), end = frameAt(a, s + w);
        if (k > 0 || side < 0) half.push_back({start.point, start.out, size.height, size.depth, false});
        half.push_back({f.point, f.out, size.height, size.depth, true});
        if (k + 1 == kGumTeeth) half.push_back({end.point, end.out, size.height, size.depth, false});
      }
      s += w;
    }
    if (side < 0) std::reverse(half.begin(), half.end());
    gum.insert(gum.end(), half.begin(), half.end());
  }
  addGum(gum, upper, mesh);
  computeNormals(mesh);
  return mesh;
}

}  // namespace

Teeth buildTeeth(const Rig& rig) {
  const auto& lips = rig.lips;
  const Vec3 line = lips.control[controlIndex(lips, kUpperRight, 3, 0)];  // inner line centre
  const Vec3 l = lips.control[rig.corner_l], r = lips.control[rig.corner_r];
  const double scale = mouthWidth(rig, lips.control.data()) / 50;
  const double midX = 0.5 * (l.x() + r.x());
  Teeth teeth;
  teeth.upper = arch({26, 30, line.z() - 5.5, line.y() - 3.0, midX, scale, 1}, kUpper, true);
  // The lower incisors' and canines' edges 3.7 mm above the rest of the arch's: 0.5 mm
  // above the lip line, a 3.5 mm overbite (2-4 mm is normal) 5 mm behind the upper
  // incisors' front, the canines inside the upper canines as in a normal bite.
  Arch lower{24, 29, line.z() - 6.8, line.y() - 3.2, midX, scale, 1};
  lower.front_lift = 3.7, lower.front_setback = 5.0;
  lower.front_length = (kLower[0].width + kLower[1].width + kLower[2].width) * scale;
  lower.fade_length = 1.5 * scale;
  teeth.lower = arch(lower, kLower, false);
  return teeth;
}

}  // namespace phonoscope::face
