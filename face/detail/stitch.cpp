#include "face/detail/stitch.h"

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

RingSample ringSample(int k, int m) {
  const int half = m - 1;
  k %= 4 * half;
  if (k <= 2 * half)  // upper lip, right corner to left corner
    return k <= half ? RingSample{kUpperRight, 1 - double(k) / half}
                     : RingSample{kUpperLeft, double(k - half) / half};
  int j = k - 2 * half;  // lower lip, left corner back to the right
  return j <= half ? RingSample{kLowerLeft, 1 - double(j) / half}
                   : RingSample{kLowerRight, double(j - half) / half};
}

PatchBlend ringBlend(const LipPatches& lips, int k, int m, double v) {
  const RingSample s = ringSample(k, m);
  return patchBlend(lips, s.patch, s.u, v);
}

RingPoint ringPoint(const Rig& rig, int k, int m, double v) {
  RingPoint p;
  for (auto [index, w] : ringBlend(rig.lips, k, m, v)) {
    p.position += w * rig.lips.control[index];
    p.jaw += w * rig.lip_jaw_weight[index];
    p.protrusion += w * rig.lip_protrusion_weight[index];
  }
  return p;
}

std::vector<glm::uvec3> offStrip(const LipSeam& seam, const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::uvec3> kept;
  for (size_t t = 0; t < triangles.size(); ++t)
    if (!seam.strip[t]) kept.push_back(triangles[t]);
  return kept;
}

std::vector<unsigned> innerRing(const LipSurface& lips) {
  std::vector<unsigned> ring = lips.inner_upper;
  ring.insert(ring.end(), lips.inner_lower.rbegin() + 1, lips.inner_lower.rend() - 1);
  return ring;
}

glm::vec3 loopCentre(const std::vector<unsigned>& loop, const std::vector<glm::vec3>& positions) {
  glm::vec3 centre(0.f);
  for (unsigned v : loop) centre += positions[v] / float(loop.size());
  return centre;
}

void zipLoops(const std::vector<unsigned>& a, const std::vector<double>& sa, bool a_forward,
              const std::vector<unsigned>& b, const std::vector<double>& sb, double period,
              std::vector<glm::uvec3>& out) {
  const size_t na = a.size(), nb = b.size();
  auto add = [&](unsigned p, unsigned q, unsigned r) {
    if (p != q && q != r && p != r) out.emplace_back(p, q, r);
  };
  size_t i = 0, j = 0;
  while (i < na || j < nb) {
    double nextA = i + 1 < na ? sa[i + 1] : sa[0] + period;
    double nextB = j + 1 < nb ? sb[j + 1] : sb[0] + period;
    if (j >= nb || (i < na && nextA <= nextB)) {
      unsigned p = a[i], q = a[(i + 1) % na], r = b[j % nb];
      a_forward ? add(q, p, r) : add(p, q, r);
      ++i;
    } else {
      unsigned p = b[j], q = b[(j + 1) % nb], r = a[i % na];
      a_forward ? add(r, p, q) : add(r, q, p);
      ++j;
    }
  }
}

void zipRings(const std::vector<unsigned>& a, int ma, bool a_forward,
              const std::vector<unsigned>& b, int mb, std::vector<glm::uvec3>& out) {
  auto positions = [](size_t count, int m) {
    std::vector<double> s;
    for (size_t k = 0; k < count; ++k) s.push_back(double(k) / (m - 1));
    return s;
  };
  zipLoops(a, positions(a.size(), ma), a_forward, b, positions(b.size(), mb), 4, out);
}

void zipAround(std::vector<unsigned> band, bool band_forward, std::vector<unsigned> loop,
               const std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& out) {
  const glm::vec3 centre = loopCentre(loop, positions);
  const std::vector<double> sl = anglesAround(loop, positions, centre, 0);
  const std::vector<double> sb = anglesAround(band, positions, centre, sl[0]);
  zipLoops(band, sb, band_forward, loop, sl, 2 * M_PI, out);
}

std::vector<double> anglesAround(std::vector<unsigned>& loop, const std::vector<glm::vec3>& positions,
                                 const glm::vec3& centre, double start) {
  auto angle = [&](unsigned v) {
    const glm::vec3 d = positions[v] - centre;
    return M_PI - std::atan2(d.y, d.x);  // 0 toward -x, pi/2 up, pi toward +x
  };
  size_t first = 0;
  double nearest = 1e9;
  for (size_t k = 0; k < loop.size(); ++k) {
    double gap = std::abs(std::remainder(angle(loop[k]) - start, 2 * M_PI));
    if (gap < nearest) nearest = gap, first = k;
  }
  std::rotate(loop.begin(), loop.begin() + first, loop.end());
  std::vector<double> s = {start + std::remainder(angle(loop[0]) - start, 2 * M_PI)};
  for (size_t k = 1; k < loop.size(); ++k)
    s.push_back(s.back() + std::remainder(angle(loop[k]) - angle(loop[k - 1]), 2 * M_PI));
  return s;
}

}  // namespace phonoscope::face
