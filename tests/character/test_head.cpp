#include "test_head.h"

namespace phonoscope::test {

TestHead headWithoutMouthInterior(const face::HeadOptions& options, int lip_samples, double unit,
                                  const face::Vec3& shift) {
  const face::FaceModel model = face::makeFace(options);
  face::PoseOptions pose;
  pose.lip_samples = lip_samples;
  const face::PosedFace posed = face::poseFace(model, {}, pose);
  auto carry = [&](const face::Vec3& p) { return face::Vec3(unit * p + shift); };
  TestHead head;
  std::vector<unsigned> remap(posed.mesh.positions.size(), ~0u);
  for (const auto* part : {&posed.lips, &posed.skin, &posed.seam, &posed.linings, &posed.eyeballs, &posed.brows})
    for (size_t t = part->first_triangle; t < part->end_triangle; ++t) {
      glm::uvec3 tri = posed.mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        unsigned& v = remap[tri[k]];
        if (v == ~0u) {
          v = unsigned(head.mesh.positions.size());
          const glm::vec3& p = posed.mesh.positions[tri[k]];
          const face::Vec3 q = carry(face::Vec3(p.x, p.y, p.z));
          head.mesh.positions.emplace_back(q.x(), q.y(), q.z());
          head.mesh.materials.push_back(face::Material::Skin);
        }
        tri[k] = v;
      }
      head.mesh.triangles.push_back(tri);
    }
  face::computeNormals(head.mesh);
  for (const auto& [name, p] : model.head.landmarks) head.landmarks[name] = carry(p);
  return head;
}

}  // namespace phonoscope::test
