#include "face/detail/gltf_mesh.h"

#include "face/detail/character_rigging.h"
#include "image/image.h"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <tuple>

namespace phonoscope::face {

namespace {

constexpr int kTriangles = 4;  // glTF primitive mode

// A node's local transform: its matrix, or translation * rotation * scale.
glm::dmat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

// The nodes under `node` that use a mesh, with their world transforms. `depth` counts the
// ancestors, to refuse a node hierarchy with a cycle (glTF requires a tree).
void meshNodes(const tinygltf::Model& model, int node, const glm::dmat4& parent,
               std::vector<std::pair<int, glm::dmat4>>& out, std::size_t depth = 0) {
  if (node < 0 || node >= int(model.nodes.size())) throw std::runtime_error("node " + std::to_string(node) + " does not exist");
  if (depth >= model.nodes.size()) throw std::runtime_error("the nodes' children make a cycle");
  const tinygltf::Node& n = model.nodes[node];
  if (n.mesh >= int(model.meshes.size())) throw std::runtime_error("node " + std::to_string(node) + " names a missing mesh");
  const glm::dmat4 world = parent * localTransform(n);
  if (n.mesh >= 0) out.emplace_back(n.mesh, world);
  for (int child : n.children) meshNodes(model, child, world, out, depth + 1);
}

// Item `index` of one of the file's arrays, or "`what` INDEX does not exist".
template <class T>
const T& item(const std::vector<T>& items, int index, const char* what) {
  if (index < 0 || index >= int(items.size())) throw std::runtime_error(std::string(what) + " " + std::to_string(index) + " does not exist");
  return items[index];
}

// Element i of an accessor: its bytes, all of them within the buffer.
const unsigned char* element(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t i) {
  const tinygltf::BufferView& view = item(model.bufferViews, a.bufferView, "buffer view");
  const int stride = a.ByteStride(view);
  if (stride <= 0) throw std::runtime_error("an accessor has a bad byte stride");
  const tinygltf::Buffer& buffer = item(model.buffers, view.buffer, "buffer");
  if (i >= buffer.data.size()) throw std::runtime_error("an accessor runs past its buffer");
  const size_t at = view.byteOffset + a.byteOffset + i * size_t(stride);
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType), components = tinygltf::GetNumComponentsInType(a.type);
  if (size <= 0 || components <= 0) throw std::runtime_error("an accessor of an unknown type");
  if (at + size_t(size) * size_t(components) > buffer.data.size()) throw std::runtime_error("an accessor runs past its buffer");
  return buffer.data.data() + at;
}

// Component k of an element as a T, wherever the file aligned it.
template <class T>
T component(const unsigned char* element, int k) {
  T value;
  std::memcpy(&value, element + k * sizeof(T), sizeof(T));
  return value;
}

unsigned indexAt(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t i) {
  const unsigned char* p = element(model, a, i);
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return component<std::uint16_t>(p, 0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return component<std::uint32_t>(p, 0);
    default: throw std::runtime_error("indices of an unknown component type");
  }
}

// A vertex's identity as stored: its accessor and its index in it.
using VertexKey = std::pair<int, size_t>;

// Keeps an image's file as it is (PNG or JPEG), undecoded, in Image::image.
bool keepImageFile(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                   int size, void*) {
  image->image.assign(bytes, bytes + size);
  return true;
}

// The file's materials: base colour factor and, when PNG or JPEG, the base colour texture.
std::vector<SurfaceMaterial> surfaceMaterials(const tinygltf::Model& model) {
  std::vector<SurfaceMaterial> out;
  for (const tinygltf::Material& m : model.materials) {
    SurfaceMaterial s;
    s.name = m.name;
    const auto& f = m.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) s.base_colour = glm::vec4(f[0], f[1], f[2], f[3]);
    s.metallic = float(m.pbrMetallicRoughness.metallicFactor), s.roughness = float(m.pbrMetallicRoughness.roughnessFactor);
    const int texture = m.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0 && texture < int(model.textures.size())) {
      const int source = model.textures[texture].source;
      if (source >= 0 && source < int(model.images.size())) {
        const std::vector<unsigned char>& bytes = model.images[source].image;
        const std::string file(bytes.begin(), bytes.end());
        s.image_mime = image::textureFileMime(file);
        if (!s.image_mime.empty()) s.image = std::make_shared<const std::string>(file);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

// TEXCOORD_0 element i: floats, or normalised unsigned bytes or shorts.
glm::vec2 texcoordAt(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t i) {
  const unsigned char* p = element(model, a, i);
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return glm::vec2(component<float>(p, 0), component<float>(p, 1));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return glm::vec2(p[0], p[1]) / 255.f;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return glm::vec2(component<std::uint16_t>(p, 0), component<std::uint16_t>(p, 1)) / 65535.f;
    default: throw std::runtime_error("texture coordinates of an unknown component type");
  }
}

// The primitive's TEXCOORD_0 accessor, or null.
const tinygltf::Accessor* texcoords(const tinygltf::Model& model, const tinygltf::Primitive& primitive, size_t count) {
  auto it = primitive.attributes.find("TEXCOORD_0");
  if (it == primitive.attributes.end()) return nullptr;
  const tinygltf::Accessor& a = item(model.accessors, it->second, "accessor");
  if (a.type != TINYGLTF_TYPE_VEC2 || a.bufferView < 0 || a.count != count)
    throw std::runtime_error("TEXCOORD_0 must be VEC2, one per position");
  return &a;
}

// Appends a primitive's triangles; vertices of the same key are one (`seen`).
void addPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const glm::dmat4& world,
                  std::map<VertexKey, unsigned>& seen, TriangleMesh& mesh) {
  if (primitive.mode != kTriangles) throw std::runtime_error("a primitive is not triangles");
  auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) throw std::runtime_error("a primitive has no positions");
  const tinygltf::Accessor& a = item(model.accessors, position->second, "accessor");
  if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.bufferView < 0)
    throw std::runtime_error("positions must be float VEC3");
  if (a.count > 0) element(model, a, a.count - 1);  // in its buffer, before allocating for it
  std::vector<unsigned> vertex(a.count);
  const tinygltf::Accessor* uv = texcoords(model, primitive, a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* f = element(model, a, i);
    const glm::dvec4 p = world * glm::dvec4(component<float>(f, 0), component<float>(f, 1), component<float>(f, 2), 1.0);
    const glm::vec3 q(p.x, p.y, p.z);
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) throw std::runtime_error("a position is not finite");
    auto [it, fresh] = seen.emplace(VertexKey(position->second, i), unsigned(mesh.positions.size()));
    if (fresh) mesh.positions.push_back(q), mesh.materials.push_back(Material::Skin);
    vertex[i] = it->second;
  }
  const tinygltf::Accessor* indices = primitive.indices >= 0 ? &item(model.accessors, primitive.indices, "accessor") : nullptr;
  const size_t corners = indices ? indices->count : a.count;
  for (size_t k = 0; k + 2 < corners; k += 3) {
    glm::uvec3 t;
    glm::vec2 corner[3] = {};
    for (int c = 0; c < 3; ++c) {
      const size_t i = indices ? indexAt(model, *indices, k + c) : k + c;
      if (i >= vertex.size()) throw std::runtime_error("an index is past the positions");
      t[c] = vertex[i];
      if (uv) corner[c] = texcoordAt(model, *uv, i);
    }
    if (t.x == t.y || t.y == t.z || t.x == t.z) continue;
    mesh.triangles.push_back(t), mesh.triangle_surfaces.push_back(primitive.material);
    mesh.corner_uvs.insert(mesh.corner_uvs.end(), corner, corner + 3);
  }
}

// Welds the vertices that share a position, come from different accessors (primitives) and
// face the same way (n_a . n_b > 0, normals from each one's own triangles): the two sides of
// a seam between the pieces of one surface. The vertices of a position that face apart, or
// that one accessor stores apart (lips lying on each other, as a file meant them), stay apart.
TriangleMesh weldSeams(const TriangleMesh& mesh, const std::vector<int>& accessor) {
  std::map<std::tuple<float, float, float>, std::vector<unsigned>> at;
  for (unsigned v = 0; v < mesh.positions.size(); ++v)
    at[{mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z}].push_back(v);
  std::vector<unsigned> target(mesh.positions.size());
  for (unsigned v = 0; v < target.size(); ++v) target[v] = v;
  for (const auto& [p, group] : at)
    for (size_t i = 1; i < group.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (target[group[j]] == group[j] && accessor[group[i]] != accessor[group[j]] &&
            glm::dot(mesh.normals[group[i]], mesh.normals[group[j]]) > 0) {
          target[group[i]] = group[j];
          break;
        }
  TriangleMesh out;
  std::vector<unsigned> index(mesh.positions.size());
  for (unsigned v = 0; v < mesh.positions.size(); ++v)
    if (target[v] == v) index[v] = unsigned(out.positions.size()), out.positions.push_back(mesh.positions[v]),
                        out.materials.push_back(mesh.materials[v]);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3 s = mesh.triangles[t], w(index[target[s.x]], index[target[s.y]], index[target[s.z]]);
    if (w.x == w.y || w.y == w.z || w.x == w.z) continue;
    out.triangles.push_back(w);
    if (!mesh.corner_uvs.empty()) out.corner_uvs.insert(out.corner_uvs.end(), &mesh.corner_uvs[3 * t], &mesh.corner_uvs[3 * t] + 3);
    if (!mesh.triangle_surfaces.empty()) out.triangle_surfaces.push_back(mesh.triangle_surfaces[t]);
  }
  out.surface_materials = mesh.surface_materials;
  computeNormals(out);
  return out;
}

}  // namespace

TriangleMesh readGltfMesh(const std::string& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageFile, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool read = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                           : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!read) throw std::runtime_error(path + ": not a readable glTF file (" + error.substr(0, error.find('\n')) + ")");
  std::vector<std::pair<int, glm::dmat4>> nodes;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  try {
    if (scene < int(model.scenes.size()))
      for (int root : model.scenes[scene].nodes) meshNodes(model, root, glm::dmat4(1.0), nodes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (nodes.empty()) throw std::runtime_error(path + ": no mesh in the scene");
  if (nodes.size() > 1)
    throw std::runtime_error(path + ": several meshes (" + std::to_string(nodes.size()) + " nodes); rig one head per file");
  TriangleMesh mesh;
  std::map<VertexKey, unsigned> seen;
  {
    try {
      for (const tinygltf::Primitive& p : model.meshes[nodes[0].first].primitives)
        addPrimitive(model, p, nodes[0].second, seen, mesh);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    computeNormals(mesh);
    mesh.surface_materials = surfaceMaterials(model);
    bool textured = false;
    for (const tinygltf::Primitive& p : model.meshes[nodes[0].first].primitives)
      textured = textured || p.attributes.count("TEXCOORD_0");
    if (!textured) mesh.corner_uvs.clear();
    bool surfaced = false;
    for (int& s : mesh.triangle_surfaces) {
      if (s >= int(mesh.surface_materials.size())) s = -1;
      surfaced = surfaced || s >= 0;
    }
    if (!surfaced) mesh.triangle_surfaces.clear(), mesh.surface_materials.clear();
  }
  // Welded only when the vertices as stored leave the surface in pieces (split at its seams).
  std::vector<int> accessor(mesh.positions.size());
  for (const auto& [key, v] : seen) accessor[v] = key.first;
  const auto parts = connectedParts(mesh);
  return parts.size() > 1 && parts[1].size() * 4 >= parts[0].size() ? weldSeams(mesh, accessor) : mesh;
}

}  // namespace phonoscope::face
