#include "render/detail/own_look.h"

#include <glm/common.hpp>

#include <algorithm>
#include <map>
#include <tuple>

namespace phonoscope::render {

namespace {

using face::TriangleMesh;

int surfaceOf(const TriangleMesh& mesh, std::size_t t) {
  const int s = t < mesh.triangle_surfaces.size() ? mesh.triangle_surfaces[t] : -1;
  return s >= 0 && std::size_t(s) < mesh.surface_materials.size() ? s : -1;
}

// Corner colour (the header's rule).
glm::vec4 cornerColour(const TriangleMesh& mesh, unsigned v, int surface) {
  const bool coloured = v < mesh.vertex_colours.size();
  if (surface < 0) return coloured ? mesh.vertex_colours[v] : glm::vec4(0.f);
  glm::vec3 c = glm::vec3(mesh.surface_materials[surface].base_colour);
  if (coloured) c *= glm::mix(glm::vec3(1.f), glm::vec3(mesh.vertex_colours[v]), mesh.vertex_colours[v].w);
  return glm::vec4(c, 1.f);
}

}  // namespace

bool hasOwnLook(const TriangleMesh& mesh) {
  if (!mesh.vertex_colours.empty()) return true;
  for (std::size_t t = 0; t < mesh.triangle_surfaces.size(); ++t)
    if (surfaceOf(mesh, t) >= 0) return true;
  return false;
}

OwnLookVertices ownLookVertices(const TriangleMesh& mesh, bool (*two_sided)(face::Material)) {
  OwnLookVertices out;
  const auto material = [&](unsigned v) { return mesh.materials.empty() ? face::Material::Skin : mesh.materials[v]; };
  const bool uvs = mesh.corner_uvs.size() == 3 * mesh.triangles.size();
  // Triangles in run order: culled first, then two-sided; within each, by texture.
  struct Keyed {
    bool two;
    int texture;
    std::size_t t;
  };
  std::vector<Keyed> order;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3& tri = mesh.triangles[t];
    const int s = surfaceOf(mesh, t);
    const bool two = two_sided(material(tri.x)) || two_sided(material(tri.y)) || two_sided(material(tri.z));
    order.push_back({two, s >= 0 && mesh.surface_materials[s].image ? s : -1, t});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const Keyed& a, const Keyed& b) { return std::tie(a.two, a.texture) < std::tie(b.two, b.texture); });
  std::map<std::tuple<unsigned, int, float, float>, unsigned> split;
  for (const Keyed& k : order) {
    const int s = surfaceOf(mesh, k.t);
    glm::uvec3 gpu;
    for (int c = 0; c < 3; ++c) {
      const unsigned v = mesh.triangles[k.t][c];
      const glm::vec2 uv = uvs ? mesh.corner_uvs[3 * k.t + c] : glm::vec2(0.f);
      auto [it, fresh] = split.emplace(std::make_tuple(v, s, uv.x, uv.y), unsigned(out.source.size()));
      if (fresh)
        out.source.push_back(v), out.materials.push_back(material(v)), out.colours.push_back(cornerColour(mesh, v, s)),
            out.uvs.push_back(uv);
      gpu[c] = it->second;
    }
    if (out.runs.empty() || out.runs.back().culled == k.two || out.runs.back().surface != k.texture)
      out.runs.push_back({out.triangles.size(), 0, !k.two, k.texture});
    ++out.runs.back().count;
    out.triangles.push_back(gpu);
  }
  return out;
}

bool sameLook(const TriangleMesh& a, const TriangleMesh& b) {
  const auto sameSurface = [](const face::SurfaceMaterial& x, const face::SurfaceMaterial& y) {
    return x.base_colour == y.base_colour && (x.image == y.image || (x.image && y.image && *x.image == *y.image));
  };
  return a.positions.size() == b.positions.size() && a.triangles == b.triangles && a.materials == b.materials &&
         a.corner_uvs == b.corner_uvs && a.triangle_surfaces == b.triangle_surfaces &&
         a.vertex_colours == b.vertex_colours &&
         std::equal(a.surface_materials.begin(), a.surface_materials.end(), b.surface_materials.begin(),
                    b.surface_materials.end(), sameSurface);
}

}  // namespace phonoscope::render
