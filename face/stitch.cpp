#include "face/stitch.h"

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

// A merge of the two samplings by ring position; each step advances the ring whose next
// sample comes first and adds the triangle it sweeps (none where the strip is one edge).
void zipRings(const std::vector<unsigned>& a, int ma, bool a_forward,
              const std::vector<unsigned>& b, int mb, std::vector<glm::uvec3>& out) {
  const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
  const long da = ma - 1, db = mb - 1;  // ring position of a[i] is i / da, of b[j] is j / db
  auto add = [&](unsigned p, unsigned q, unsigned r) {
    if (p != q && q != r && p != r) out.emplace_back(p, q, r);
  };
  long i = 0, j = 0;
  while (i < na || j < nb) {
    bool stepA = j >= nb || (i < na && (i + 1) * db <= (j + 1) * da);
    if (stepA) {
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

bool hasDirectedEdge(const std::vector<glm::uvec3>& triangles, unsigned from, unsigned to) {
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e)
      if (t[e] == from && t[(e + 1) % 3] == to) return true;
  return false;
}

}  // namespace phonoscope::face
