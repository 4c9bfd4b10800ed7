// A head's own look (face/mesh.h: surface materials with their textures, vertex colours)
// laid out for the GPU. Internal to the render library.
//
// The GPU takes one UV and one colour per vertex, a head gives UVs per triangle corner:
// corners of one vertex that differ in UV or in surface material become vertices of their
// own (split at the seams), each remembering its source vertex, so that a frame uploads
// only the source positions and normals gathered through `source`. The triangles are
// ordered for drawing in runs of one culling mode and one texture.
//
// Each vertex's colour: on a triangle with surface material s, s's linear base colour
// times its vertex colour where it has one (c_v = mix(1, rgb, w)), w = 1; elsewhere its
// vertex colour (rgb, w), or (0, 0, 0, 0): the material's palette colour.
#pragma once

#include "face/mesh.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <vector>

namespace phonoscope::render {

// True when the mesh has a surface material on some triangle or vertex colours: drawn by
// the own-look path; otherwise by the palette alone.
bool hasOwnLook(const face::TriangleMesh& mesh);

// A run of triangles drawn with one call.
struct LookRun {
  std::size_t first = 0, count = 0;  // in OwnLookVertices::triangles
  bool culled = true;                // back faces culled (no two-sided material on it)
  int surface = -1;                  // the surface material whose image it samples, -1 none
};

struct OwnLookVertices {
  std::vector<unsigned> source;         // per GPU vertex, its vertex in the mesh
  std::vector<face::Material> materials;
  std::vector<glm::vec4> colours;       // linear RGB, and how much it stands for the look
  std::vector<glm::vec2> uvs;
  std::vector<glm::uvec3> triangles;    // into the GPU vertices, in run order
  std::vector<LookRun> runs;
};

// `two_sided(m)`: whether material m is drawn without culling (the renderer's rule).
OwnLookVertices ownLookVertices(const face::TriangleMesh& mesh, bool (*two_sided)(face::Material));

// Whether two meshes look the same apart from their positions and normals (the GPU
// vertices need no rebuilding).
bool sameLook(const face::TriangleMesh& a, const face::TriangleMesh& b);

}  // namespace phonoscope::render
