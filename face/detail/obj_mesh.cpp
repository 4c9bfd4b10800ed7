#include "face/detail/obj_mesh.h"

#include "common/text.h"
#include "image/image.h"

#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

namespace phonoscope::face {

namespace {

namespace fs = std::filesystem;

// `name` (as an OBJ or MTL file gives it) in `folder`: refused when it leads outside the
// folder (absolute, "..", or a link out) and when it is not a file.
fs::path inFolder(const fs::path& folder, const std::string& name, const char* what) {
  const fs::path shown = folder / name;
  if (name.empty()) throw std::runtime_error(folder.string() + ": an empty " + what + " name");
  const fs::path base = fs::weakly_canonical(folder), file = fs::weakly_canonical(shown);
  const fs::path relative = file.lexically_relative(base);
  if (fs::path(name).is_absolute() || relative.empty() || *relative.begin() == "..")
    throw std::runtime_error(shown.string() + ": the " + what + " lies outside the OBJ's folder");
  if (!fs::is_regular_file(file)) throw std::runtime_error(shown.string() + ": " + what + " not found");
  return shown;
}

// A texture's file, checked (PNG or JPEG, within the size limits) before it is kept.
std::string readTexture(const fs::path& file) {
  std::string bytes = common::readTextFile(file.string(), "texture image", image::kMaxTextureFileBytes);
  image::textureFileSize(bytes, file.string());
  return bytes;
}

// tinyobjloader's reader of the MTL files that mtllib names, kept to the OBJ's folder; the
// first failure is kept (tinyobjloader goes on without the file) and thrown by the caller.
class FolderMaterials : public tinyobj::MaterialReader {
 public:
  explicit FolderMaterials(fs::path folder) : folder_(std::move(folder)) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warning, std::string* error) override {
    try {
      const fs::path file = inFolder(folder_, name, "material file");
      std::ifstream in(file);
      if (!in) throw std::runtime_error(file.string() + ": cannot read the material file");
      tinyobj::LoadMtl(names, materials, &in, warning, error);
      return true;
    } catch (const std::exception& e) {
      if (failure_.empty()) failure_ = e.what();
      return false;
    }
  }
  const std::string& failure() const { return failure_; }

 private:
  fs::path folder_;
  std::string failure_;
};

float linear(float srgb) { return float(srgbToLinear(std::clamp(srgb, 0.f, 1.f))); }

SurfaceMaterial surfaceMaterial(const tinyobj::material_t& m, const fs::path& folder) {
  SurfaceMaterial s;
  s.name = m.name;
  s.base_colour = glm::vec4(linear(m.diffuse[0]), linear(m.diffuse[1]), linear(m.diffuse[2]), std::clamp(m.dissolve, 0.f, 1.f));
  s.metallic = 0, s.roughness = 1;
  if (!m.diffuse_texname.empty()) {
    std::string file = readTexture(inFolder(folder, m.diffuse_texname, "texture image"));
    s.image_mime = image::textureFileMime(file);
    s.image = std::make_shared<const std::string>(std::move(file));
  }
  return s;
}

// Positions, and the vertex colours: our material labels when every vertex has one, else
// the file's own colours.
void addVertices(const tinyobj::attrib_t& attrib, const std::string& path, TriangleMesh& mesh) {
  const size_t n = attrib.vertices.size() / 3;
  MaterialLabels labels;
  const bool coloured = attrib.colors.size() == 3 * n;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 p(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::runtime_error(path + ": vertex " + std::to_string(i) + " is not finite");
    mesh.positions.push_back(p);
    if (!coloured) continue;
    const float* c = &attrib.colors[3 * i];
    std::array<std::uint8_t, 3> byte;
    bool whole = true;  // a label is written as byte / 255
    for (int k = 0; k < 3; ++k) {
      byte[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.f, 1.f) * 255));
      whole = whole && std::abs(byte[k] - c[k] * 255) < 1e-3f;
    }
    labels.see(i, byte, whole);
    mesh.vertex_colours.emplace_back(linear(c[0]), linear(c[1]), linear(c[2]), 1.f);
  }
  if (!coloured || !labels.apply(mesh)) mesh.materials.assign(n, Material::Skin);
}

// The faces (triangulated by tinyobjloader) with their corners' UVs and usemtl groups.
void addTriangles(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes, size_t surfaces,
                  const std::string& path, TriangleMesh& mesh) {
  const size_t n = mesh.positions.size(), uvs = attrib.texcoords.size() / 2;
  bool textured = false;
  for (const tinyobj::shape_t& shape : shapes) {
    const auto& indices = shape.mesh.indices;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      if (shape.mesh.num_face_vertices[f] != 3) throw std::runtime_error(path + ": a face cannot be triangulated");
      glm::uvec3 t;
      glm::vec2 corner[3] = {};
      for (int c = 0; c < 3; ++c) {
        const tinyobj::index_t& i = indices.at(3 * f + c);
        if (i.vertex_index < 0 || size_t(i.vertex_index) >= n || size_t(i.texcoord_index + 1) > uvs)
          throw std::runtime_error(path + ": a face indexes a vertex or texture coordinate that does not exist");
        t[c] = unsigned(i.vertex_index);
        if (i.texcoord_index >= 0)
          textured = true, corner[c] = {attrib.texcoords[2 * i.texcoord_index], 1 - attrib.texcoords[2 * i.texcoord_index + 1]};
      }
      if (t.x == t.y || t.y == t.z || t.x == t.z) continue;
      const int surface = shape.mesh.material_ids.at(f);
      mesh.triangles.push_back(t);
      mesh.triangle_surfaces.push_back(surface >= 0 && size_t(surface) < surfaces ? surface : -1);
      mesh.corner_uvs.insert(mesh.corner_uvs.end(), corner, corner + 3);
    }
  }
  if (!textured) mesh.corner_uvs.clear();
}

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TriangleMesh readObjMesh(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the mesh file");
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  FolderMaterials reader(folder);
  const bool read = tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in, &reader, true, false);
  if (!reader.failure().empty()) throw std::runtime_error(reader.failure());
  if (!read || !error.empty()) throw std::runtime_error(path + ": not a readable OBJ/PLY mesh (" + firstLine(error) + ")");
  TriangleMesh mesh;
  addVertices(attrib, path, mesh);
  if (mesh.positions.empty()) throw std::runtime_error(path + ": not a readable OBJ/PLY mesh (no vertices)");
  // Our own files' materials are labelled per vertex; their MTL is for other programs.
  const bool ours = attrib.colors.size() == attrib.vertices.size() && mesh.vertex_colours.empty();
  addTriangles(attrib, shapes, ours ? 0 : materials.size(), path, mesh);
  bool surfaced = false;
  for (int s : mesh.triangle_surfaces) surfaced = surfaced || s >= 0;
  if (surfaced)
    for (const tinyobj::material_t& m : materials) mesh.surface_materials.push_back(surfaceMaterial(m, folder));
  else
    mesh.triangle_surfaces.clear();
  computeNormals(mesh);
  return mesh;
}

namespace {

// The material of a triangle's usemtl group: its vertices' most frequent, the first's on a tie.
Material triangleMaterial(const TriangleMesh& mesh, const glm::uvec3& t) {
  const Material a = mesh.materials[t.x], b = mesh.materials[t.y], c = mesh.materials[t.z];
  return (b == c && a != b) ? b : a;
}

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

void writeMtl(const std::vector<bool>& used, const std::string& path) {
  File file(std::fopen(path.c_str(), "w"), std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot write the material file");
  std::fprintf(file.get(), "# Phonoscope's face materials (face/material.h): Kd is the sRGB colour\n");
  for (int k = 0; k < kMaterialCount; ++k) {
    if (!used[k]) continue;
    const MaterialLook& look = materialLook(Material(k));
    std::fprintf(file.get(), "\nnewmtl %s\nKd %.6g %.6g %.6g\nd 1\nillum 2\n", look.name, look.srgb.r, look.srgb.g, look.srgb.b);
  }
  if (std::ferror(file.get()) || std::fclose(file.release()) != 0) throw std::runtime_error(path + ": cannot write the material file");
}

}  // namespace

void writeObjMesh(const TriangleMesh& mesh, const std::string& path, const std::string& mtl_path) {
  const auto materialOf = [&](size_t v) { return mesh.materials.empty() ? Material::Skin : mesh.materials[v]; };
  File file(std::fopen(path.c_str(), "w"), std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot write the mesh");
  std::FILE* out = file.get();
  std::fprintf(out, "# Phonoscope mesh: millimetres in the face frame; the vertex colours label the materials\n");
  if (!mtl_path.empty()) std::fprintf(out, "mtllib %s\n", fs::path(mtl_path).filename().string().c_str());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    const auto& c = materialLook(materialOf(i)).ply_colour;
    std::fprintf(out, "v %.9g %.9g %.9g %.9g %.9g %.9g\n", p.x, p.y, p.z, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  }
  std::vector<bool> used(kMaterialCount, false);
  int group = -1;
  for (const glm::uvec3& t : mesh.triangles) {
    const int m = int(mesh.materials.empty() ? Material::Skin : triangleMaterial(mesh, t));
    if (!mtl_path.empty() && m != group) std::fprintf(out, "usemtl %s\n", materialName(Material(m))), group = m;
    used[m] = true;
    std::fprintf(out, "f %u %u %u\n", t.x + 1, t.y + 1, t.z + 1);
  }
  if (std::ferror(out) || std::fclose(file.release()) != 0) throw std::runtime_error(path + ": cannot write the mesh");
  if (!mtl_path.empty()) writeMtl(used, mtl_path);
}

}  // namespace phonoscope::face
