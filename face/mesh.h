// Triangle meshes as plain data: what the face model hands to the renderer and to the
// exporters. Positions in millimetres in the face frame (+x the face's left, +y up, +z out
// toward a frontal camera); one material per vertex, so the renderer can shade lips,
// skin, teeth, eyes and the mouth cavity differently from one vertex buffer.
#pragma once

#include "face/material.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace phonoscope::face {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;       // unit, per vertex (computeNormals fills them)
  std::vector<Material> materials;      // per vertex
  std::vector<glm::uvec3> triangles;    // counter-clockwise seen from outside
};

// Area-weighted vertex normals from the triangles.
void computeNormals(TriangleMesh& mesh);

// Appends `part` to `mesh` (indices shifted).
void append(TriangleMesh& mesh, const TriangleMesh& part);

// Axis-aligned bounds of the positions.
void bounds(const TriangleMesh& mesh, glm::vec3& lo, glm::vec3& hi);

// OBJ or PLY by the file's extension, through OpenMesh (reading also .glb and .gltf,
// through TinyGLTF: face/detail/gltf_mesh.h). Throws with the path and the problem on
// failure. Materials are kept in PLY (as vertex colours, materialLook's ply_colour), not
// in OBJ or glTF.
void writeMesh(const TriangleMesh& mesh, const std::string& path);
TriangleMesh readMesh(const std::string& path);

}  // namespace phonoscope::face
