// Triangle meshes as plain data: what the face model hands to the renderer and to the
// exporters. Positions in millimetres in the face frame (+x the face's left, +y up, +z out
// toward a frontal camera); one material per vertex, so the renderer can shade lips,
// skin, teeth, eyes and the mouth cavity differently from one vertex buffer.
#pragma once

#include "face/material.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace phonoscope::face {

// A head's own surface material, as its file brings it (a glTF material, or an OBJ's MTL
// material): the renderer draws its triangles with it, lit as skin; the glTF exporter
// writes it.
struct SurfaceMaterial {
  std::string name;
  glm::vec4 base_colour{1, 1, 1, 1};  // linear RGBA (glTF's baseColorFactor)
  float metallic = 1, roughness = 1;  // glTF's factors (and its defaults)
  // The base colour texture's encoded file (PNG or JPEG), or null: shared, so the meshes
  // posed from one head (a clip's frames) hold one copy and tell it is the same by pointer.
  std::shared_ptr<const std::string> image;
  std::string image_mime;  // "image/png" or "image/jpeg" when `image` is set
};

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;       // unit, per vertex (computeNormals fills them)
  std::vector<Material> materials;      // per vertex
  std::vector<glm::uvec3> triangles;    // counter-clockwise seen from outside
  // Optional, a read head's own (empty otherwise): texture coordinates per triangle corner
  // (corner k of triangle t at 3t + k, so a vertex on a UV seam keeps each side's; glTF's
  // TEXCOORD_0: u right, v down the image), and per triangle an index into
  // `surface_materials` (-1: none, shaded by `materials`).
  std::vector<glm::vec2> corner_uvs;
  std::vector<int> triangle_surfaces;
  std::vector<SurfaceMaterial> surface_materials;
  // Optional, a read head's own vertex colours (a PLY's red green blue, an OBJ's "v x y z
  // r g b"), empty otherwise: per vertex linear RGB and, in w, how much the colour stands
  // for the vertex's look (1 its own colour; 0 none, its `materials` entry's; between, a
  // blend): appended parts without colours get w = 0.
  std::vector<glm::vec4> vertex_colours;
  // Optional, empty otherwise: per vertex a linear RGB multiplier of the skin's colour
  // (face/skin_tint.h), computed once per face from its rest positions and carried
  // through posing; the renderer applies it to Skin vertices only.
  std::vector<glm::vec3> skin_tints;
};

// Area-weighted vertex normals from the triangles.
void computeNormals(TriangleMesh& mesh);

// Appends `part` to `mesh` (indices shifted; when either has UVs, surface materials, vertex
// colours or skin tints, the other's corners get UV (0, 0), its triangles none, its vertices
// w = 0 and tint 1).
void append(TriangleMesh& mesh, const TriangleMesh& part);

// Axis-aligned bounds of the positions.
void bounds(const TriangleMesh& mesh, glm::vec3& lo, glm::vec3& hi);

// OBJ or PLY by the file's extension: PLY through OpenMesh, OBJ through tinyobjloader
// (face/detail/obj_mesh.h); reading also .glb and .gltf, through TinyGLTF
// (face/detail/gltf_mesh.h). Throws with the path and the problem on failure.
// Materials are kept as vertex colours, materialLook's ply_colour, in PLY and OBJ ("v x y z
// r g b"); a file whose every vertex carries such a label reads back as those materials.
// Other vertex colours are read into vertex_colours. An OBJ is written with its MTL beside
// it (same stem, ".mtl": one material per Material in use, `usemtl` groups) unless
// `obj_materials_file` is false; its vt, usemtl groups and MTL (Kd, d/Tr, map_Kd) are read
// into corner_uvs, triangle_surfaces and surface_materials, as glTF's TEXCOORD_0 and
// materials are.
void writeMesh(const TriangleMesh& mesh, const std::string& path, bool obj_materials_file = true);
TriangleMesh readMesh(const std::string& path);

// How the mesh readers take a file's vertex colours: as our material labels
// (materialLook's ply_colour) when every vertex has one, else as the file's own colours.
// Each vertex's colour is seen in order, then `apply` decides.
class MaterialLabels {
 public:
  // Vertex `vertex`'s colour as bytes; `exact` when the file held it as whole bytes (a
  // label is written so).
  void see(std::size_t vertex, const std::array<std::uint8_t, 3>& colour, bool exact = true);
  // When all `mesh`'s vertices were labels: its materials set to them, its vertex colours
  // dropped; true then. Else `mesh` is left as it is.
  bool apply(TriangleMesh& mesh);

 private:
  std::vector<Material> labels_;  // the labels of the first vertices, while each had one
};

}  // namespace phonoscope::face
