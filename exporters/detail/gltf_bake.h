// Internal to the glTF exporter: the rest face and its morph targets as baked for the file
// (metres, glTF's axes), and each frame's target weights. gltf.cpp bakes one target per
// parameter (with in-betweens) and writes the file; gltf_arkit.cpp bakes ARKit's 52.
#pragma once

#include "exporters/exporter.h"
#include "face/character.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phonoscope::exporters::detail {

struct GltfTarget {
  std::string name;
  std::vector<glm::vec3> positions, normals;  // deltas, metres
  std::vector<std::uint32_t> moved;           // vertices it moves
};

struct GltfBake {
  std::vector<glm::vec3> positions, normals;  // the rest face, metres
  std::vector<face::Material> triangle_materials;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::vec2> corner_uvs;                // the head's own, per triangle corner, or empty
  std::vector<glm::vec2> uvs;                       // per vertex, after splitAtUvSeams
  std::vector<int> triangle_surfaces;               // into surface_materials, -1 none; or empty
  std::vector<face::SurfaceMaterial> surface_materials;
  // The head's own vertex colours as glTF's COLOR_0 (which multiplies the base colour):
  // mix(1, rgb, w) per vertex (face/mesh.h's vertex_colours), or empty.
  std::vector<glm::vec3> colours;
  std::vector<GltfTarget> targets;
  std::vector<std::vector<float>> weights;  // per frame, per target
  std::string description;                  // what the targets are, for the file's extras
};

// The rest face of `face` (no targets yet).
GltfBake restBake(const face::Character& face, face::TriangleMesh& rest);
// The face at `pose`, checked to keep the rest topology.
face::TriangleMesh posedMesh(const face::Character& face, const face::TriangleMesh& rest, const face::Pose& pose);
// The target from the face `a` to the face `b`; tiny deltas are zeroed.
GltfTarget meshTarget(const std::string& name, const face::TriangleMesh& a, const face::TriangleMesh& b);

// ARKit's 52 as targets (exporters/blendshapes.h), the weights solved per frame.
// Gives each vertex one UV: a vertex whose corners carry different UVs becomes one vertex
// per UV (positions, normals and target deltas copied), the triangles renumbered.
void splitAtUvSeams(GltfBake& b);

GltfBake arkitBake(const face::Character& face, const speechmap::FrameTracks& input, const ExportOptions& options);

}  // namespace phonoscope::exporters::detail
