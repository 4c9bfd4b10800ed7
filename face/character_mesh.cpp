// A character's head mesh: reading it within the limits, its connected parts, and its
// parts bound to the rig (face/detail/character_rigging.h).
#include "face/character.h"
#include "face/detail/character_rigging.h"
#include "face/detail/ply_check.h"
#include "face/detail/topology.h"

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <fstream>
#include <unordered_map>
#include <stdexcept>

namespace phonoscope::face {

namespace {

constexpr double kSeveralMeshesShare = 0.25;  // a second part this big, apart from the first, is another mesh

bool isGltf(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".glb" || ext == ".gltf";
}

// The vertices a mesh file declares: PLY's header (the body is checked as it is read), OBJ's
// "v" lines.
std::uintmax_t declaredVertices(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".ply") return plyVertexCount(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uintmax_t count = 0;
  while (std::getline(in, line))
    if (line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) ++count;
  return count;
}

Vec3 position(const TriangleMesh& mesh, unsigned v) {
  return Vec3(mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z);
}

// A small part turns with the jaw (lower teeth) or stays (eyes, upper teeth), as its
// centre's jaw weight is over a half or not.
double rigidJawWeight(const Rig& rig, const TriangleMesh& head, const std::vector<unsigned>& part) {
  Vec3 centre = Vec3::Zero();
  for (unsigned v : part) centre += position(head, v) / double(part.size());
  return jawWeight(rig, centre) >= 0.5 ? 1.0 : 0.0;
}

// Whether two parts lie apart: their bounding boxes do not overlap (a second head beside the
// first, not its hair, eyes or clothes).
bool apart(const TriangleMesh& mesh, const std::vector<unsigned>& a, const std::vector<unsigned>& b) {
  auto box = [&mesh](const std::vector<unsigned>& part) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (unsigned v : part) lo = glm::min(lo, mesh.positions[v]), hi = glm::max(hi, mesh.positions[v]);
    return std::pair(lo, hi);
  };
  const auto [alo, ahi] = box(a);
  const auto [blo, bhi] = box(b);
  return glm::any(glm::lessThan(ahi, blo)) || glm::any(glm::lessThan(bhi, alo));
}

// Directed edges used twice (two faces winding an edge the same way, or a third face on it).
std::size_t nonManifoldEdges(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++uses[(std::uint64_t(t[e]) << 32) | t[(e + 1) % 3]];
  std::size_t wrong = 0;
  for (const auto& [edge, n] : uses) wrong += n > 1;
  return wrong;
}

}  // namespace

std::vector<std::vector<unsigned>> connectedParts(const TriangleMesh& mesh) {
  DisjointSets sets(mesh.positions.size());
  std::vector<bool> used(mesh.positions.size(), false);
  for (const auto& t : mesh.triangles) {
    used[t.x] = used[t.y] = used[t.z] = true;
    sets.join(t.x, t.y);
    sets.join(t.x, t.z);
  }
  std::map<unsigned, std::vector<unsigned>> parts;
  for (unsigned v = 0; v < mesh.positions.size(); ++v)
    if (used[v]) parts[sets.root(v)].push_back(v);
  std::vector<std::vector<unsigned>> out;
  for (auto& [r, vertices] : parts) out.push_back(std::move(vertices));
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return out;
}

TriangleMesh readHeadMesh(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": mesh file not found");
  const std::uintmax_t bytes = fs::file_size(path);
  if (bytes > kMaxHeadFileBytes)
    throw std::runtime_error(path + ": mesh file of " + std::to_string(bytes >> 20) + " MiB is past the limit of " +
                             std::to_string(kMaxHeadFileBytes >> 20) + " MiB");
  const std::uintmax_t declared = isGltf(path) ? 0 : declaredVertices(path);  // glTF: its buffers are in the size
  auto requireWithinLimit = [&](std::uintmax_t vertices) {
    if (vertices > kMaxHeadVertices)
      throw std::runtime_error(path + ": " + std::to_string(vertices) + " vertices are past the limit of " +
                               std::to_string(kMaxHeadVertices));
  };
  requireWithinLimit(declared);
  TriangleMesh mesh = readMesh(path);
  requireWithinLimit(mesh.positions.size());
  // OpenMesh (PLY) splits the vertices of faces it cannot add; glTF and OBJ keep them.
  const bool ply = std::filesystem::path(path).extension() == ".ply";
  const std::size_t wrong = ply ? mesh.positions.size() - std::size_t(std::min<std::uintmax_t>(declared, mesh.positions.size())) : nonManifoldEdges(mesh);
  if (wrong > 0)
    throw std::runtime_error(path + ": the mesh is not manifold (" + std::to_string(wrong) +
                             (ply ? " vertices of edges" : " edges") +
                             " shared by more than two faces, or wound the same way twice)");
  const auto parts = connectedParts(mesh);
  if (parts.empty()) throw std::runtime_error(path + ": the mesh has no triangles");
  for (std::size_t k = 1; k < parts.size() && parts[k].size() >= kSeveralMeshesShare * parts[0].size(); ++k)
    if (apart(mesh, parts[0], parts[k]))
      throw std::runtime_error(path + ": several meshes (connected parts of " + std::to_string(parts[0].size()) + " and " +
                               std::to_string(parts[k].size()) + " vertices apart); rig one head per file");
  return mesh;
}

CharacterRigging::CharacterRigging(const Character& c)
    : lips(c.rig, c.rig.lips.control, c.rig.lip_jaw_weight, c.rig.lip_protrusion_weight),
      skin(c.rig, {}, {}, {}),
      parts(jawOnly(c.rig), {}, {}, {}),
      rest_width(mouthWidth(c.rig, c.rig.lips.control.data())) {
  const auto connected = connectedParts(c.head);
  skin_vertices = connected.front();
  std::vector<Vec3> rest, part_rest;
  std::vector<double> jaw, protrusion, part_jaw;
  for (unsigned v : skin_vertices) {
    const Vec3 p = position(c.head, v);
    rest.push_back(p), jaw.push_back(jawWeight(c.rig, p)), protrusion.push_back(protrusionWeight(c.rig, p));
  }
  skin = Deformer(c.rig, rest, jaw, protrusion);
  for (size_t k = 1; k < connected.size(); ++k) {
    const double w = rigidJawWeight(c.rig, c.head, connected[k]);
    for (unsigned v : connected[k]) part_vertices.push_back(v), part_rest.push_back(position(c.head, v)), part_jaw.push_back(w);
  }
  parts = Deformer(jawOnly(c.rig), part_rest, part_jaw, std::vector<double>(part_rest.size(), 0.0));
  if (c.added_teeth) {
    teeth = std::make_unique<Teeth>(buildTeeth(c.rig));
    const size_t n = teeth->lower.positions.size();
    lower_teeth = std::make_unique<Deformer>(jawOnly(c.rig), restPositions(teeth->lower), std::vector<double>(n, 1.0),
                                             std::vector<double>(n, 0.0));
  }
  if (c.added_cavity) {
    cavity = std::make_unique<Cavity>(buildCavity(c.rig, HeadOptions{}.mouth_ring_samples));
    cavity_deformer = std::make_unique<BlendedDeformer>(c.rig, restPositions(cavity->mesh), cavity->weights);
  }
}

}  // namespace phonoscope::face
