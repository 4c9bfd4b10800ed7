#include "face/detail/topology.h"

#include <algorithm>
#include <map>

namespace phonoscope::face {

bool hasDirectedEdge(const std::vector<glm::uvec3>& triangles, unsigned from, unsigned to) {
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e)
      if (edgeEnds(t, e) == std::pair(from, to)) return true;
  return false;
}

std::vector<std::vector<unsigned>> adjacencyList(const std::vector<glm::uvec3>& triangles,
                                                 std::size_t vertex_count) {
  std::vector<std::vector<unsigned>> neighbours(vertex_count);
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) {
      auto [a, b] = edgeEnds(t, e);
      neighbours[a].push_back(b), neighbours[b].push_back(a);
    }
  return neighbours;
}

std::vector<unsigned> boundaryLoop(const std::vector<glm::uvec3>& strip, const std::vector<bool>& excluded) {
  std::map<std::pair<unsigned, unsigned>, int> uses;  // per undirected edge
  std::vector<std::pair<unsigned, unsigned>> candidates;
  for (const auto& t : strip)
    for (int e = 0; e < 3; ++e) {
      auto [a, b] = edgeEnds(t, e);
      ++uses[{std::min(a, b), std::max(a, b)}];
      if (!excluded[a] && !excluded[b]) candidates.emplace_back(a, b);
    }
  std::map<unsigned, unsigned> next;
  for (auto [a, b] : candidates)
    if (uses[{std::min(a, b), std::max(a, b)}] == 1) next[a] = b;
  if (next.empty()) return {};
  std::vector<unsigned> loop = {next.begin()->first};
  while (loop.size() <= next.size()) {
    auto it = next.find(loop.back());
    if (it == next.end()) return {};
    if (it->second == loop.front()) break;
    loop.push_back(it->second);
  }
  if (loop.size() != next.size()) return {};
  return loop;
}

}  // namespace phonoscope::face
