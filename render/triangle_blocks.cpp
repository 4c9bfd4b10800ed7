#include "render/detail/triangle_blocks.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace phonoscope::render {
namespace {

// The low 10 bits of x spread to every third bit (bits 0, 3, ..., 27).
std::uint32_t spreadBits(std::uint32_t x) {
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}

// `group` sorted by the Morton code of its centroids quantised to 1024 steps a side of
// their bounds (ties keep their order).
void mortonOrder(std::vector<glm::uvec3>& group, const std::vector<glm::vec3>& positions) {
  std::vector<glm::vec3> centroids;
  centroids.reserve(group.size());
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::uvec3& t : group) {
    centroids.push_back((positions[t.x] + positions[t.y] + positions[t.z]) / 3.f);
    lo = glm::min(lo, centroids.back()), hi = glm::max(hi, centroids.back());
  }
  const glm::vec3 scale = 1023.f / glm::max(hi - lo, glm::vec3(1e-6f));
  std::vector<std::pair<std::uint32_t, std::size_t>> keys;
  keys.reserve(group.size());
  for (std::size_t i = 0; i < group.size(); ++i) {
    const glm::vec3 q = glm::clamp((centroids[i] - lo) * scale, 0.f, 1023.f);
    const std::uint32_t code =
        spreadBits(std::uint32_t(q.x)) | spreadBits(std::uint32_t(q.y)) << 1 | spreadBits(std::uint32_t(q.z)) << 2;
    keys.push_back({code, i});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<glm::uvec3> sorted;
  sorted.reserve(group.size());
  for (const auto& key : keys) sorted.push_back(group[key.second]);
  group = std::move(sorted);
}

// Appends `group` to the drawing order in blocks of at most kBlockTriangles.
void appendBlocks(TriangleBlocks& out, const std::vector<glm::uvec3>& group, bool one_sided) {
  for (std::size_t first = 0; first < group.size(); first += kBlockTriangles)
    out.blocks.push_back({out.triangles.size() + first, std::min(kBlockTriangles, group.size() - first), one_sided});
  out.triangles.insert(out.triangles.end(), group.begin(), group.end());
}

bool overlap(const glm::ivec4& a, const glm::ivec4& b) {
  return a.z > 0 && a.w > 0 && b.z > 0 && b.w > 0 && a.x < b.x + b.z && b.x < a.x + a.z && a.y < b.y + b.w &&
         b.y < a.y + a.w;
}

// Whether the block within `bounds` may cover a pixel of `box`.
bool mayCover(const BlockBounds& bounds, const glm::mat4& to_clip, const glm::ivec4& viewport, const glm::ivec4& box) {
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? bounds.hi.x : bounds.lo.x, corner & 2 ? bounds.hi.y : bounds.lo.y,
                      corner & 4 ? bounds.hi.z : bounds.lo.z);
    const glm::vec4 clip = to_clip * glm::vec4(p, 1.f);
    if (!(clip.w > 1e-6f)) return true;  // behind the camera: its rectangle is unbounded
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc), hi = glm::max(hi, ndc);
  }
  return overlap(pixelBox(viewport, lo, hi), box);
}

}  // namespace

TriangleBlocks blockTriangles(const std::vector<glm::uvec3>& triangles, const std::vector<char>& two_sided,
                              const std::vector<glm::vec3>& positions) {
  std::vector<glm::uvec3> one, two;
  for (const glm::uvec3& t : triangles) (two_sided[t.x] || two_sided[t.y] || two_sided[t.z] ? two : one).push_back(t);
  mortonOrder(one, positions);
  mortonOrder(two, positions);
  TriangleBlocks out;
  out.triangles.reserve(triangles.size());
  appendBlocks(out, one, true);
  appendBlocks(out, two, false);
  return out;
}

std::vector<BlockBounds> blockBounds(const TriangleBlocks& blocks, const std::vector<glm::vec3>& positions) {
  std::vector<BlockBounds> out;
  out.reserve(blocks.blocks.size());
  for (const TriangleRange& b : blocks.blocks) {
    BlockBounds box{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (std::size_t i = b.first; i < b.first + b.count; ++i)
      for (int k = 0; k < 3; ++k) {
        const glm::vec3& p = positions[blocks.triangles[i][k]];
        box.lo = glm::min(box.lo, p), box.hi = glm::max(box.hi, p);
      }
    out.push_back(box);
  }
  return out;
}

glm::ivec4 pixelBox(const glm::ivec4& viewport, const glm::vec2& lo, const glm::vec2& hi) {
  const int x0 = std::max(viewport.x, viewport.x + int(std::floor((lo.x * 0.5f + 0.5f) * viewport.z)) - 1);
  const int x1 = std::min(viewport.x + viewport.z, viewport.x + int(std::ceil((hi.x * 0.5f + 0.5f) * viewport.z)) + 1);
  const int y0 = std::max(viewport.y, viewport.y + int(std::floor((0.5f - hi.y * 0.5f) * viewport.w)) - 1);
  const int y1 = std::min(viewport.y + viewport.w, viewport.y + int(std::ceil((0.5f - lo.y * 0.5f) * viewport.w)) + 1);
  return x1 > x0 && y1 > y0 ? glm::ivec4(x0, y0, x1 - x0, y1 - y0) : glm::ivec4(viewport.x, viewport.y, 0, 0);
}

std::vector<TriangleRange> rangesInBox(const TriangleBlocks& blocks, const std::vector<BlockBounds>& bounds,
                                       const glm::mat4& to_clip, const glm::ivec4& viewport, const glm::ivec4& box) {
  std::vector<TriangleRange> out;
  for (std::size_t k = 0; k < blocks.blocks.size(); ++k) {
    if (!mayCover(bounds[k], to_clip, viewport, box)) continue;
    const TriangleRange& b = blocks.blocks[k];
    if (!out.empty() && out.back().first + out.back().count == b.first && out.back().one_sided == b.one_sided)
      out.back().count += b.count;
    else
      out.push_back(b);
  }
  return out;
}

std::vector<TriangleRange> allRanges(const TriangleBlocks& blocks) {
  std::vector<TriangleRange> out;
  for (const TriangleRange& b : blocks.blocks)
    if (!out.empty() && out.back().one_sided == b.one_sided)
      out.back().count += b.count;
    else
      out.push_back(b);
  return out;
}

}  // namespace phonoscope::render
