// The mesh's triangles in the order the renderer draws them, cut into spatial blocks, so
// that a partial redraw (a box of pixels around what changed) draws only the blocks that
// may cover the box. llvmpipe shades every vertex and sets up every triangle it is given
// before the scissor rejects it; most of a talking face (the skull, the hair, the
// shoulders) lies outside the mouth's box and need not be given at all.
//
// The order: the triangles with no two-sided material first (drawn with back faces culled),
// then the rest; within each group in Morton (Z-curve) order of their centroids, so that
// consecutive triangles lie near each other; each group cut into blocks of at most
// kBlockTriangles. A block is drawn when the screen rectangle of its bounding box (its 8
// corners projected) meets the box, or when a corner lies behind the camera: it is never
// left out where it could cover a pixel of the box.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <vector>

namespace phonoscope::render {

inline constexpr std::size_t kBlockTriangles = 64;

// Triangles [first, first + count) of the drawing order, all one-sided or all two-sided.
struct TriangleRange {
  std::size_t first = 0, count = 0;
  bool one_sided = true;
};

struct TriangleBlocks {
  std::vector<glm::uvec3> triangles;  // the drawing order
  std::vector<TriangleRange> blocks;  // consecutive, covering `triangles`
};

// Axis-aligned bounds of a block's vertices.
struct BlockBounds {
  glm::vec3 lo{0.f}, hi{0.f};
};

// `triangles` (indices into `positions`) in drawing order and blocks; `two_sided[v]` says
// whether vertex v's material is drawn from both sides (a triangle touching one is).
TriangleBlocks blockTriangles(const std::vector<glm::uvec3>& triangles, const std::vector<char>& two_sided,
                              const std::vector<glm::vec3>& positions);

// Each block's bounds at `positions` (the frame's), one per block.
std::vector<BlockBounds> blockBounds(const TriangleBlocks& blocks, const std::vector<glm::vec3>& positions);

// The pixel box (x, y, width, height; rows from the top) of a camera's viewport (x, y,
// width, height) that NDC bounds [lo, hi] cover, a pixel wider each side, clipped to the
// viewport; width or height 0 when they miss it. NDC +1 in y is the viewport's first row.
glm::ivec4 pixelBox(const glm::ivec4& viewport, const glm::vec2& lo, const glm::vec2& hi);

// The ranges to draw for the pixel box `box` of a camera seen through `to_clip`
// (projection * view) in `viewport`: the blocks that may cover it, consecutive ones merged.
std::vector<TriangleRange> rangesInBox(const TriangleBlocks& blocks, const std::vector<BlockBounds>& bounds,
                                       const glm::mat4& to_clip, const glm::ivec4& viewport, const glm::ivec4& box);

// Every triangle: at most two ranges (the one-sided ones, then the two-sided ones).
std::vector<TriangleRange> allRanges(const TriangleBlocks& blocks);

}  // namespace phonoscope::render
