#include "face/detail/shoulders.h"

#include <cmath>

namespace phonoscope::face {

TriangleMesh buildShoulders(const HeadShape& shape) {
  const Eigen::Vector3d centre(0, -200, -95), radii(165, 105, 100);
  constexpr int kSegments = 32, kRings = 14;  // around the vertical axis; pole to pole
  TriangleMesh mesh;
  auto add = [&](double polar, double azimuth) {
    Eigen::Vector3d d(std::sin(polar) * std::sin(azimuth), std::cos(polar), std::sin(polar) * std::cos(azimuth));
    const Eigen::Vector3d p = shape.place(centre + radii.cwiseProduct(d));
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
    mesh.materials.push_back(Material::Cloth);
  };
  add(0, 0);
  for (int r = 1; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) add(M_PI * r / kRings, 2 * M_PI * s / kSegments);
  add(M_PI, 0);
  const unsigned bottom = unsigned(mesh.positions.size() - 1);
  auto at = [](int r, int s) { return unsigned(1 + (r - 1) * kSegments + s % kSegments); };
  for (int s = 0; s < kSegments; ++s) {  // counter-clockwise seen from outside
    mesh.triangles.emplace_back(0u, at(1, s), at(1, s + 1));
    for (int r = 1; r + 1 < kRings; ++r) {
      mesh.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      mesh.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
    mesh.triangles.emplace_back(at(kRings - 1, s), bottom, at(kRings - 1, s + 1));
  }
  computeNormals(mesh);
  return mesh;
}

}  // namespace phonoscope::face
