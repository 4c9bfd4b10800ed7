// Internal to the face library (face/detail/). The few topology questions the head
// builder asks of a triangle list (vertex indices, counter-clockwise seen from outside):
// whether a directed edge exists, each vertex's neighbours, the loop of edges around a
// strip of triangles. Each is a walk over the triangles, with results in their order; no
// half-edge structure is built for them.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace phonoscope::face {

// Edge e (0..2) of a triangle in its winding: t[e] -> t[e + 1 mod 3].
inline std::pair<unsigned, unsigned> edgeEnds(const glm::uvec3& t, int e) { return {t[e], t[(e + 1) % 3]}; }

// Whether some triangle contains the directed edge from -> to.
bool hasDirectedEdge(const std::vector<glm::uvec3>& triangles, unsigned from, unsigned to);

// Per vertex, the other ends of its edges, one entry per triangle side (an inner edge
// appears twice), in the order of the triangles and their edges.
std::vector<std::vector<unsigned>> adjacencyList(const std::vector<glm::uvec3>& triangles,
                                                 std::size_t vertex_count);

// The edges of `strip` that only one of its triangles uses and that touch no `excluded`
// vertex, chained along their winding into one closed loop that starts at its smallest
// vertex; empty when they do not form exactly one loop.
std::vector<unsigned> boundaryLoop(const std::vector<glm::uvec3>& strip, const std::vector<bool>& excluded);

// Disjoint sets of 0..n-1 (union-find with path halving), for the connected parts of a
// mesh or of a vertex's fan.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  unsigned root(unsigned v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  // b's set joins a's (a's root stays the root).
  void join(unsigned a, unsigned b) { parent_[root(b)] = root(a); }

 private:
  std::vector<unsigned> parent_;
};

}  // namespace phonoscope::face
