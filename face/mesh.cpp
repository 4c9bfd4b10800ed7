#include "face/mesh.h"

#include "face/detail/gltf_mesh.h"
#include "face/detail/ply_check.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <glm/geometric.hpp>

#include <filesystem>
#include <stdexcept>

namespace phonoscope::face {

namespace {
using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh reports on standard output; errors here are thrown as messages instead.
void silenceOpenMesh() {
  omout().disable();
  omlog().disable();
  omerr().disable();
}
}  // namespace

void computeNormals(TriangleMesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0.f));
  for (const auto& t : mesh.triangles) {
    const auto &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    glm::vec3 n = glm::cross(b - a, c - a);  // length = twice the area: area weighting
    mesh.normals[t.x] += n, mesh.normals[t.y] += n, mesh.normals[t.z] += n;
  }
  for (auto& n : mesh.normals) {
    float l = glm::length(n);
    n = l > 0 ? n / l : glm::vec3(0, 0, 1);
  }
}

void append(TriangleMesh& mesh, const TriangleMesh& part) {
  unsigned offset = static_cast<unsigned>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
  mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
  mesh.materials.insert(mesh.materials.end(), part.materials.begin(), part.materials.end());
  for (const auto& t : part.triangles) mesh.triangles.push_back(t + glm::uvec3(offset));
  if (!mesh.corner_uvs.empty() || !part.corner_uvs.empty()) {
    mesh.corner_uvs.resize(3 * (mesh.triangles.size() - part.triangles.size()), glm::vec2(0.f));
    if (part.corner_uvs.empty()) mesh.corner_uvs.resize(3 * mesh.triangles.size(), glm::vec2(0.f));
    else mesh.corner_uvs.insert(mesh.corner_uvs.end(), part.corner_uvs.begin(), part.corner_uvs.end());
  }
  if (!mesh.surface_materials.empty() || !part.surface_materials.empty()) {
    const int shift = int(mesh.surface_materials.size());
    mesh.triangle_surfaces.resize(mesh.triangles.size() - part.triangles.size(), -1);
    for (size_t t = 0; t < part.triangles.size(); ++t)
      mesh.triangle_surfaces.push_back(t < part.triangle_surfaces.size() && part.triangle_surfaces[t] >= 0
                                           ? part.triangle_surfaces[t] + shift : -1);
    mesh.surface_materials.insert(mesh.surface_materials.end(), part.surface_materials.begin(), part.surface_materials.end());
  }
}

void bounds(const TriangleMesh& mesh, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
  for (const auto& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
}

void writeMesh(const TriangleMesh& mesh, const std::string& path) {
  silenceOpenMesh();
  OMesh om;
  om.request_vertex_colors();
  std::vector<OMesh::VertexHandle> v;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    v.push_back(om.add_vertex(OMesh::Point(p.x, p.y, p.z)));
    const auto& c = materialLook(mesh.materials[i]).ply_colour;
    om.set_color(v.back(), OMesh::Color(c[0], c[1], c[2]));
  }
  for (const auto& t : mesh.triangles) om.add_face(v[t.x], v[t.y], v[t.z]);
  OpenMesh::IO::Options options;
  if (std::filesystem::path(path).extension() == ".ply") options += OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::write_mesh(om, path, options))
    throw std::runtime_error(path + ": cannot write the mesh (OBJ or PLY by extension)");
}

TriangleMesh readMesh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": mesh file not found");
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".glb" || ext == ".gltf") return readGltfMesh(path);
  if (ext == ".ply") checkPly(path);
  silenceOpenMesh();
  OMesh om;
  om.request_vertex_colors();
  // Vertex colours are PLY's materials; OBJ's unofficial "v x y z r g b" colours are not
  // read (OpenMesh casts them to bytes unchecked).
  OpenMesh::IO::Options options;
  if (ext == ".ply") options += OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::read_mesh(om, path, options) || om.n_vertices() == 0)
    throw std::runtime_error(path + ": not a readable OBJ/PLY mesh");
  TriangleMesh mesh;
  om.triangulate();
  for (auto vh : om.vertices()) {
    auto p = om.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::runtime_error(path + ": vertex " + std::to_string(vh.idx()) + " is not finite");
    mesh.positions.emplace_back(p[0], p[1], p[2]);
    Material m = Material::Skin;
    if (options.vertex_has_color()) {
      auto c = om.color(vh);
      for (int k = 0; k < kMaterialCount; ++k) {
        const auto& label = materialLook(static_cast<Material>(k)).ply_colour;
        if (c[0] == label[0] && c[1] == label[1] && c[2] == label[2]) m = static_cast<Material>(k);
      }
    }
    mesh.materials.push_back(m);
  }
  for (auto fh : om.faces()) {
    glm::uvec3 t;
    int k = 0;
    for (auto vh : om.fv_range(fh)) t[k++] = static_cast<unsigned>(vh.idx());
    mesh.triangles.push_back(t);
  }
  computeNormals(mesh);
  return mesh;
}

}  // namespace phonoscope::face
