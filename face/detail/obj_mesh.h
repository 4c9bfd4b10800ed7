// Internal to the face library (face/detail/). Wavefront OBJ heads with their MTL
// materials, read through tinyobjloader and written by hand.
//
// Reading: positions as the file numbers them (faces triangulated), "v x y z r g b" vertex
// colours (sRGB display values 0..1) when every vertex has them, vt per face corner (OBJ's
// v runs up the image; flipped into face/mesh.h's glTF convention, v' = 1 - v), usemtl
// groups per triangle, and the MTL files that mtllib names, each resolved in the OBJ's
// folder (a name that leads outside it is refused): Kd (sRGB -> linear, face/material.h),
// d (opacity) or Tr (1 - opacity) into the base colour's alpha, map_Kd's image file (PNG
// or JPEG, same folder rule, within image::kMaxTextureSide) into SurfaceMaterial::image.
// metallic = 0 and roughness = 1 (MTL's Kd is a matte diffuse colour).
//
// Writing: "v x y z r g b" with the material labels, and, with `mtl_path`, an MTL of the
// materials in use (Kd their sRGB colour) with each triangle in its material's usemtl group
// (its vertices' most frequent material; the first vertex's on a tie).
#pragma once

#include "face/mesh.h"

#include <string>

namespace phonoscope::face {

// Throws "path: problem" (the MTL's or the image's path for theirs).
TriangleMesh readObjMesh(const std::string& path);

// `mtl_path` empty: no MTL and no usemtl groups. Throws "path: cannot write ...".
void writeObjMesh(const TriangleMesh& mesh, const std::string& path, const std::string& mtl_path);

}  // namespace phonoscope::face
