#include "face/stitch.h"

#include <algorithm>
#include <cmath>
#include <map>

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

std::vector<std::pair<int, double>> ringBlend(const LipPatches& lips, int k, int m, double v) {
  RingSample s = ringSample(k, m);
  auto bu = bernstein(s.u), bv = bernstein(v);
  std::map<int, double> sum;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (bu[i] * bv[j] != 0) sum[controlIndex(lips, s.patch, j, i)] += bu[i] * bv[j];
  return {sum.begin(), sum.end()};
}

std::vector<unsigned> innerRing(const LipSurface& lips) {
  std::vector<unsigned> ring = lips.inner_upper;
  ring.insert(ring.end(), lips.inner_lower.rbegin() + 1, lips.inner_lower.rend() - 1);
  return ring;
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

bool hasDirectedEdge(const std::vector<glm::uvec3>& triangles, unsigned from, unsigned to) {
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e)
      if (t[e] == from && t[(e + 1) % 3] == to) return true;
  return false;
}

}  // namespace phonoscope::face
