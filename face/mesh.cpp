#include "face/mesh.h"

#include "face/detail/gltf_mesh.h"
#include "face/detail/ply_check.h"
#include "face/detail/obj_mesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <glm/geometric.hpp>

#include <filesystem>
#include <sstream>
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
  if (!mesh.vertex_colours.empty() || !part.vertex_colours.empty()) {
    mesh.vertex_colours.resize(offset, glm::vec4(0.f));
    if (part.vertex_colours.empty()) mesh.vertex_colours.resize(mesh.positions.size(), glm::vec4(0.f));
    else mesh.vertex_colours.insert(mesh.vertex_colours.end(), part.vertex_colours.begin(), part.vertex_colours.end());
  }
  if (!mesh.skin_tints.empty() || !part.skin_tints.empty()) {
    mesh.skin_tints.resize(offset, glm::vec3(1.f));
    if (part.skin_tints.empty()) mesh.skin_tints.resize(mesh.positions.size(), glm::vec3(1.f));
    else mesh.skin_tints.insert(mesh.skin_tints.end(), part.skin_tints.begin(), part.skin_tints.end());
  }
}

void MaterialLabels::see(std::size_t vertex, const std::array<std::uint8_t, 3>& colour, bool exact) {
  if (labels_.size() != vertex || !exact) return;
  for (int k = 0; k < kMaterialCount; ++k)
    if (materialLook(static_cast<Material>(k)).ply_colour == colour) return labels_.push_back(static_cast<Material>(k));
}

bool MaterialLabels::apply(TriangleMesh& mesh) {
  if (labels_.size() != mesh.positions.size()) return false;
  mesh.vertex_colours.clear();
  mesh.materials = std::move(labels_);
  return true;
}

void bounds(const TriangleMesh& mesh, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
  for (const auto& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
}

void writeMesh(const TriangleMesh& mesh, const std::string& path, bool obj_materials_file) {
  const std::filesystem::path file(path);
  if (file.extension() == ".obj")
    return writeObjMesh(mesh, path, obj_materials_file ? std::filesystem::path(file).replace_extension(".mtl").string() : "");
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
  if (file.extension() == ".ply") options += OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::write_mesh(om, path, options))
    throw std::runtime_error(path + ": cannot write the mesh (OBJ or PLY by extension)");
}

namespace {

// A PLY's vertex colours: our material labels when every vertex has one, else its own
// colours (sRGB bytes decoded to linear).
void readPlyColours(const OMesh& om, TriangleMesh& mesh) {
  MaterialLabels labels;
  for (auto vh : om.vertices()) {
    const auto c = om.color(vh);
    labels.see(size_t(vh.idx()), {c[0], c[1], c[2]});
    mesh.vertex_colours.emplace_back(srgbToLinear(c[0] / 255.0), srgbToLinear(c[1] / 255.0), srgbToLinear(c[2] / 255.0), 1.0);
  }
  labels.apply(mesh);
}

}  // namespace

TriangleMesh readMesh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": mesh file not found");
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".glb" || ext == ".gltf") return readGltfMesh(path);
  if (ext == ".obj") return readObjMesh(path);
  silenceOpenMesh();
  OMesh om;
  om.request_vertex_colors();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexColor;
  bool read = false;
  if (ext == ".ply") {
    std::istringstream checked(readCheckedPly(path));
    read = OpenMesh::IO::read_mesh(om, checked, ext, options);
  } else {
    read = OpenMesh::IO::read_mesh(om, path, options);
  }
  if (!read || om.n_vertices() == 0) throw std::runtime_error(path + ": not a readable OBJ/PLY mesh");
  TriangleMesh mesh;
  om.triangulate();
  for (auto vh : om.vertices()) {
    auto p = om.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::runtime_error(path + ": vertex " + std::to_string(vh.idx()) + " is not finite");
    mesh.positions.emplace_back(p[0], p[1], p[2]);
  }
  mesh.materials.assign(mesh.positions.size(), Material::Skin);
  if (options.vertex_has_color()) readPlyColours(om, mesh);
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
