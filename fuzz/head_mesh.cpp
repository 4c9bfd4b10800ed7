// The head mesh reader (rig HEAD): the first byte picks the format (OBJ, PLY, binary glTF,
// glTF), the rest is the file. A head read has triangles that index its vertices, finite
// positions, and UVs and surface materials that match its triangles, or it is refused.
#include "face/character.h"
#include "fuzz/fuzz.h"

#include <array>
#include <cmath>

namespace {

void requireSane(const phonoscope::face::TriangleMesh& head) {
  using phonoscope::fuzz::require;
  require(!head.triangles.empty() && head.materials.size() == head.positions.size());
  for (const glm::vec3& p : head.positions) require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  for (const glm::uvec3& t : head.triangles)
    for (int k = 0; k < 3; ++k) require(t[k] < head.positions.size());
  require(head.corner_uvs.empty() || head.corner_uvs.size() == 3 * head.triangles.size());
  require(head.triangle_surfaces.empty() || head.triangle_surfaces.size() == head.triangles.size());
  for (int s : head.triangle_surfaces) require(s >= -1 && s < int(head.surface_materials.size()));
}

void readHead(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  if (size == 0) return;
  static const std::array<const char*, 4> names{"head.obj", "head.ply", "head.glb", "head.gltf"};
  requireSane(face::readHeadMesh(fuzz::fileWith(data + 1, size - 1, names[data[0] % names.size()])));
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readHead)
