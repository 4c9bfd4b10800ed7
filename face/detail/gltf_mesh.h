// Internal to the face library (face/detail/). Reads the one mesh of a glTF 2.0 file (.glb,
// or .gltf with its buffers) through TinyGLTF: every triangle primitive of the mesh, its
// positions carried by the node's transform into the scene's frame (glTF's: metres, +y up,
// +z toward the viewer), merged; when the vertices as stored leave the surface in pieces
// (glTF splits them at UV and normal seams), those at the same position are welded.
// TEXCOORD_0 is kept per triangle corner (so welded seams keep each side's UVs), and the
// materials (base colour factor and texture, the image file undecoded) per triangle.
#pragma once

#include "face/mesh.h"

#include <string>

namespace phonoscope::face {

// Throws "path: problem": not glTF, no mesh or several (meshes or nodes using them), a
// primitive that is not triangles, positions that are not finite.
TriangleMesh readGltfMesh(const std::string& path);

}  // namespace phonoscope::face
