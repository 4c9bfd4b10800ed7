// The animated face for 3D tools as binary glTF 2.0 (.glb): the face model's mesh at rest
// (metres, +y up, +z toward the viewer, as glTF wants), one morph target per tension
// track named after it (the face at that tension 1 minus the rest face, positions and
// normals, baked from face::poseCharacter: the default face or options.character), one primitive per material with a PBR base colour,
// and an animation whose weights channel holds every frame's tensions (LINEAR, at the
// tracks' frame rate). A character's own materials (base colour and its texture, the image
// embedded) and TEXCOORD_0 are kept from its head's file. With MorphTargets::Arkit the targets are ARKit's 52 instead
// (gltf_arkit.cpp) and the weights those solved per frame. The morph blend rest + sum(w_p * target_p) linearises the muscle
// model, which is not linear in the tensions (the jaw and the lids rotate, the lips
// protrude with the narrowing, muscles act on the rotated jaw). With in_betweens K > 1 a
// parameter the face does not follow linearly becomes a chain of K targets "p@k/K" (the
// face at k/K minus at (k-1)/K) whose weights ramp one after the other, exact at the knots.
// The largest deviation from face::poseCharacter over the frames is measured and written to
// asset.extras.phonoscope, so the file says how far its blend is from the model.
#include "exporters/detail/formats.h"
#include "exporters/detail/gltf_bake.h"

#include "face/face_model.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

namespace phonoscope::exporters::detail {
namespace {

using nlohmann::ordered_json;

constexpr double kMetresPerMm = 0.001;
constexpr float kMovedMetres = 1e-6f;   // a target delta below 1 um (and its normal's
constexpr float kMovedNormal = 1e-4f;   // below this) is stored as zero
constexpr int kMaxCheckedFrames = 250;  // frames the linearisation error is measured on
constexpr double kLinearBend_mm = 0.01;  // a parameter bending less is linear (no in-betweens)

// glTF enums.
constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963, kTriangles = 4;

// The binary chunk and the JSON objects that point into it.
class GltfBuilder {
 public:
  ordered_json accessors = ordered_json::array(), views = ordered_json::array();
  std::string bin;

  // A tightly packed bufferView of `bytes` (aligned to 4); returns its index.
  int view(const void* bytes, std::size_t size, int target = 0) {
    while (bin.size() % 4) bin.push_back('\0');
    ordered_json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (target) v["target"] = target;
    bin.append(static_cast<const char*>(bytes), size);
    views.push_back(std::move(v));
    return int(views.size()) - 1;
  }

  int accessor(ordered_json a) {
    accessors.push_back(std::move(a));
    return int(accessors.size()) - 1;
  }

  // VEC3 floats as a plain accessor; min/max when asked (POSITION needs them).
  int vec3(const std::vector<glm::vec3>& data, bool bounds, int target = kArrayBuffer) {
    ordered_json a = {{"bufferView", view(data.data(), data.size() * sizeof(glm::vec3), target)},
                      {"componentType", kFloat},
                      {"count", data.size()},
                      {"type", "VEC3"}};
    if (bounds) addBounds(a, data);
    return accessor(std::move(a));
  }

  // A morph target's deltas: zeros outside `moved` (sorted vertex indices). Stored
  // sparse when that is smaller, with no data at all when nothing moves.
  int delta(const std::vector<glm::vec3>& data, const std::vector<std::uint32_t>& moved,
            int& moved_view, bool bounds) {
    if (moved.size() * 16 >= data.size() * 12) return vec3(data, bounds);
    ordered_json a = {{"componentType", kFloat}, {"count", data.size()}, {"type", "VEC3"}};
    if (bounds) addBounds(a, data);
    if (!moved.empty()) {
      std::vector<glm::vec3> values;
      for (std::uint32_t i : moved) values.push_back(data[i]);
      if (moved_view < 0) moved_view = view(moved.data(), moved.size() * 4);
      a["sparse"] = {{"count", moved.size()},
                     {"indices", {{"bufferView", moved_view}, {"componentType", kUnsignedInt}}},
                     {"values", {{"bufferView", view(values.data(), values.size() * 12)}}}};
    }
    return accessor(std::move(a));
  }

  int scalars(const std::vector<float>& data, bool bounds) {
    ordered_json a = {{"bufferView", view(data.data(), data.size() * 4)},
                      {"componentType", kFloat},
                      {"count", data.size()},
                      {"type", "SCALAR"}};
    if (bounds) {
      a["min"] = {*std::min_element(data.begin(), data.end())};
      a["max"] = {*std::max_element(data.begin(), data.end())};
    }
    return accessor(std::move(a));
  }

  int indices(const std::vector<std::uint32_t>& data, bool wide) {
    ordered_json a = {{"componentType", wide ? kUnsignedInt : kUnsignedShort},
                      {"count", data.size()},
                      {"type", "SCALAR"}};
    if (wide) {
      a["bufferView"] = view(data.data(), data.size() * 4, kElementArrayBuffer);
    } else {
      std::vector<std::uint16_t> narrow(data.begin(), data.end());
      a["bufferView"] = view(narrow.data(), narrow.size() * 2, kElementArrayBuffer);
    }
    return accessor(std::move(a));
  }

 private:
  static void addBounds(ordered_json& a, const std::vector<glm::vec3>& data) {
    glm::vec3 lo = data[0], hi = data[0];
    for (const glm::vec3& p : data) lo = glm::min(lo, p), hi = glm::max(hi, p);
    a["min"] = {lo.x, lo.y, lo.z};
    a["max"] = {hi.x, hi.y, hi.z};
  }
};

std::vector<glm::vec3> toMetres(const std::vector<glm::vec3>& mm) {
  std::vector<glm::vec3> m(mm.size());
  for (std::size_t i = 0; i < mm.size(); ++i) m[i] = mm[i] * float(kMetresPerMm);
  return m;
}

std::vector<glm::vec3> unitNormals(std::vector<glm::vec3> normals) {
  for (glm::vec3& n : normals) n = glm::length(n) > 0.5f ? glm::normalize(n) : glm::vec3(0, 0, 1);
  return normals;
}

// A triangle's material: the one most of its corners have (the first corner's on a tie).
face::Material triangleMaterial(const face::TriangleMesh& mesh, const glm::uvec3& t) {
  face::Material a = mesh.materials[t.x], b = mesh.materials[t.y], c = mesh.materials[t.z];
  return (b == c && a != b) ? b : a;
}

// Largest distance (mm) between the face at tension 0.5 and the midpoint of 0 and 1.
double midpointBend_mm(const face::TriangleMesh& rest, const face::TriangleMesh& half,
                       const face::TriangleMesh& full) {
  double worst = 0;
  for (std::size_t i = 0; i < rest.positions.size(); ++i)
    worst = std::max(worst, double(glm::length(0.5f * (rest.positions[i] + full.positions[i]) -
                                               half.positions[i])));
  return worst;
}

// A parameter's target ramps over the tension span from..to.
struct Ramp {
  std::string parameter;
  double from = 0, to = 1;
  float weight(double tension) const { return float(std::clamp((tension - from) / (to - from), 0.0, 1.0)); }
};

// One target per parameter (the face at tension 1 minus rest), or with in-betweens K a
// chain "p@k/K" of the face at k/K minus at (k-1)/K for a parameter that bends.
GltfBake parameterBake(const face::Character& face, const speechmap::FrameTracks& input, const ExportOptions& options) {
  const std::vector<std::string> parameters = speechmap::parameterOrder(input);
  face::TriangleMesh rest;
  GltfBake b = restBake(face, rest);
  std::vector<Ramp> ramps;
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    const std::string& name = parameters[p];
    face::TriangleMesh full = posedMesh(face, rest, {{name, 1.0}});
    int k = 1;
    if (options.in_betweens > 1 &&
        midpointBend_mm(rest, posedMesh(face, rest, {{name, 0.5}}), full) > kLinearBend_mm)
      k = options.in_betweens;
    face::TriangleMesh previous = rest;
    for (int j = 1; j <= k; ++j) {
      const double from = double(j - 1) / k, to = double(j) / k;
      face::TriangleMesh knot = j == k ? full : posedMesh(face, rest, {{name, to}});
      b.targets.push_back(meshTarget(k == 1 ? name : name + "@" + formatNumber(to), previous, knot));
      ramps.push_back({name, from, to});
      previous = std::move(knot);
    }
    if (options.progress) options.progress(0.5 * (p + 1) / parameters.size());
  }
  for (int f = 0; f < input.frame_count; ++f) {
    std::vector<float> w;
    for (const Ramp& r : ramps) w.push_back(r.weight(input.tracks.at(r.parameter)[f]));
    b.weights.push_back(std::move(w));
  }
  b.description = options.in_betweens > 1 ? "per parameter, with in-betweens where the face bends"
                                          : "per parameter: the face at tension 1 minus rest";
  return b;
}

// Largest distance (mm) between the morph blend and face::poseCharacter over (up to
// kMaxCheckedFrames evenly spaced) frames; `checked` receives how many frames.
double linearisationError_mm(const face::Character& face, const speechmap::FrameTracks& input,
                             const ExportOptions& options,
                             const GltfBake& b, int& checked) {
  const int step = std::max(1, (input.frame_count + kMaxCheckedFrames - 1) / kMaxCheckedFrames);
  double worst = 0;
  checked = 0;
  for (int f = 0; f < input.frame_count; f += step, ++checked) {
    face::TriangleMesh exact = face::poseCharacter(face, speechmap::snapshot(input, f));
    std::vector<glm::vec3> blend = b.positions;
    const std::vector<float>& weights = b.weights[f];
    for (std::size_t t = 0; t < b.targets.size(); ++t)
      if (weights[t] != 0.f)
        for (std::uint32_t i : b.targets[t].moved) blend[i] += weights[t] * b.targets[t].positions[i];
    for (std::size_t i = 0; i < blend.size(); ++i)
      worst = std::max(worst, double(glm::length(blend[i] - exact.positions[i] * float(kMetresPerMm))));
    if (options.progress) options.progress(0.5 + 0.5 * (f + 1) / input.frame_count);
  }
  return worst / kMetresPerMm;
}

ordered_json material(face::Material m) {
  // glTF's baseColorFactor is linear light: the authored sRGB colour decoded.
  const face::MaterialLook& look = face::materialLook(m);
  const glm::dvec3 linear = face::linearRgb(m);
  const ordered_json colour = {linear.r, linear.g, linear.b, 1.0};
  ordered_json mat = {{"name", face::materialName(m)},
                      {"pbrMetallicRoughness",
                       {{"baseColorFactor", colour}, {"metallicFactor", 0.0},
                        {"roughnessFactor", look.roughness}}}};
  if (look.two_sided) mat["doubleSided"] = true;
  return mat;
}

// A head's own material; its texture, when it has one, is texture `texture`.
ordered_json surfaceMaterial(const face::SurfaceMaterial& s, int texture) {
  const glm::vec4& c = s.base_colour;
  ordered_json pbr = {{"baseColorFactor", {c.r, c.g, c.b, c.a}}, {"metallicFactor", s.metallic},
                      {"roughnessFactor", s.roughness}};
  if (texture >= 0) pbr["baseColorTexture"] = {{"index", texture}};
  ordered_json mat = {{"name", s.name}, {"pbrMetallicRoughness", pbr}};
  if (c.a < 1) mat["alphaMode"] = "BLEND";
  return mat;
}

// The primitive a triangle goes in: its surface material's (kMaterialCount + index) when
// it has one; else, when a corner has a colour of its own (COLOR_0 not white), the white
// material of the vertex colours (kMaterialCount + surface count); else its face
// material's.
int primitiveOf(const GltfBake& b, std::size_t t) {
  if (!b.triangle_surfaces.empty() && b.triangle_surfaces[t] >= 0) return face::kMaterialCount + b.triangle_surfaces[t];
  if (!b.colours.empty())
    for (int c = 0; c < 3; ++c)
      if (b.colours[b.triangles[t][c]] != glm::vec3(1.f)) return face::kMaterialCount + int(b.surface_materials.size());
  return int(b.triangle_materials[t]);
}

// The material of vertex-coloured skin: white, so COLOR_0 is the colour; skin's roughness.
ordered_json vertexColourMaterial() {
  return {{"name", "vertex_colours"},
          {"pbrMetallicRoughness",
           {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0},
            {"roughnessFactor", face::materialLook(face::Material::Skin).roughness}}}};
}

std::string glb(const ordered_json& doc, std::string bin) {
  std::string json = doc.dump();
  while (json.size() % 4) json.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');
  auto u32 = [](std::string& out, std::uint32_t v) {
    char bytes[4];
    std::memcpy(bytes, &v, 4);  // glTF is little-endian, as the machines we build on
    out.append(bytes, 4);
  };
  std::string out;
  u32(out, 0x46546C67);  // "glTF"
  u32(out, 2);
  u32(out, std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  u32(out, std::uint32_t(json.size()));
  u32(out, 0x4E4F534A);  // "JSON"
  out += json;
  u32(out, std::uint32_t(bin.size()));
  u32(out, 0x004E4942);  // "BIN\0"
  out += bin;
  return out;
}

class GltfExporter : public Exporter {
 public:
  std::string name() const override { return "gltf"; }
  std::string extension() const override { return ".glb"; }
  std::string description() const override {
    return "binary glTF 2.0: the face mesh, a morph target per parameter, the weights animated per frame";
  }


 protected:
  void writeTracks(const speechmap::FrameTracks& input, const ExportOptions& options,
                   std::ostream& out) const override {
    static const face::Character standard = face::defaultCharacter();
    const face::Character& face = options.character ? *options.character : standard;
    requireRigParameters(input, options);
    GltfBake b = options.morph_targets == MorphTargets::Arkit ? arkitBake(face, input, options)
                                                              : parameterBake(face, input, options);
    int checked = 0;
    double error_mm = linearisationError_mm(face, input, options, b, checked);
    splitAtUvSeams(b);

    GltfBuilder g;
    ordered_json attributes = {{"POSITION", g.vec3(b.positions, true)},
                               {"NORMAL", g.vec3(b.normals, false)}};
    if (!b.uvs.empty())
      attributes["TEXCOORD_0"] = g.accessor({{"bufferView", g.view(b.uvs.data(), b.uvs.size() * sizeof(glm::vec2), kArrayBuffer)},
                                             {"componentType", kFloat}, {"count", b.uvs.size()}, {"type", "VEC2"}});
    if (!b.colours.empty()) attributes["COLOR_0"] = g.vec3(b.colours, false);
    ordered_json targets = ordered_json::array(), names = ordered_json::array();
    for (const GltfTarget& t : b.targets) {
      int movedView = -1;  // both deltas of a target share the sparse indices
      int dp = g.delta(t.positions, t.moved, movedView, true);
      int dn = g.delta(t.normals, t.moved, movedView, false);
      targets.push_back({{"POSITION", dp}, {"NORMAL", dn}});
      names.push_back(t.name);
    }
    const bool wide = b.positions.size() > 65535;
    ordered_json primitives = ordered_json::array(), materials = ordered_json::array();
    ordered_json images = ordered_json::array(), textures = ordered_json::array();
    const int surfaces = int(b.surface_materials.size());
    std::vector<int> primitive(b.triangles.size());
    for (std::size_t t = 0; t < b.triangles.size(); ++t) primitive[t] = primitiveOf(b, t);
    for (int m = 0; m < face::kMaterialCount + surfaces + (b.colours.empty() ? 0 : 1); ++m) {
      std::vector<std::uint32_t> corners;
      for (std::size_t t = 0; t < b.triangles.size(); ++t)
        if (primitive[t] == m) corners.insert(corners.end(), {b.triangles[t].x, b.triangles[t].y, b.triangles[t].z});
      if (corners.empty()) continue;
      primitives.push_back({{"attributes", attributes},
                            {"indices", g.indices(corners, wide)},
                            {"material", materials.size()},
                            {"mode", kTriangles},
                            {"targets", targets}});
      if (m < face::kMaterialCount) {
        materials.push_back(material(face::Material(m)));
        continue;
      }
      if (m == face::kMaterialCount + surfaces) {
        materials.push_back(vertexColourMaterial());
        continue;
      }
      const face::SurfaceMaterial& s = b.surface_materials[m - face::kMaterialCount];
      int texture = -1;
      if (s.image && !b.uvs.empty()) {
        images.push_back({{"bufferView", g.view(s.image->data(), s.image->size())}, {"mimeType", s.image_mime}});
        textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
        texture = int(textures.size()) - 1;
      }
      materials.push_back(surfaceMaterial(s, texture));
    }

    std::vector<float> times(input.frame_count), weights;
    for (int f = 0; f < input.frame_count; ++f) {
      times[f] = float(f / input.fps);
      for (float w : b.weights[f]) weights.push_back(w);
    }
    ordered_json mesh = {{"name", "face"},
                         {"primitives", std::move(primitives)},
                         {"weights", std::vector<double>(b.targets.size(), 0.0)},
                         {"extras", {{"targetNames", std::move(names)}}}};
    ordered_json animation = {
        {"name", input.method.empty() ? "speech" : input.method},
        {"samplers", {{{"input", g.scalars(times, true)},
                       {"output", g.scalars(weights, false)},
                       {"interpolation", "LINEAR"}}}},
        {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}};
    ordered_json doc = {
        {"asset",
         {{"version", "2.0"},
          {"generator", std::string("Phonoscope ") + PHONOSCOPE_VERSION},
          {"extras",
           {{"phonoscope",
             {{"fps", input.fps},
              {"frame_count", input.frame_count},
              {"morph_targets", b.description},
              {"in_betweens", options.in_betweens},
              {"linearisation_max_mm", std::round(error_mm * 1000) / 1000},
              {"linearisation_frames_checked", checked}}}}}}},
        {"scene", 0},
        {"scenes", {{{"name", "phonoscope"}, {"nodes", {0}}}}},
        {"nodes", {{{"name", "face"}, {"mesh", 0}}}},
        {"meshes", {std::move(mesh)}},
        {"materials", std::move(materials)},
        {"animations", {std::move(animation)}},
        {"accessors", std::move(g.accessors)},
        {"bufferViews", std::move(g.views)},
        {"buffers", {{{"byteLength", 0}}}}};
    if (!textures.empty()) {
      doc["images"] = std::move(images), doc["textures"] = std::move(textures);
      doc["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}}};  // LINEAR, LINEAR_MIPMAP_LINEAR
    }
    while (g.bin.size() % 4) g.bin.push_back('\0');
    doc["buffers"][0]["byteLength"] = g.bin.size();
    const std::string bytes = glb(doc, std::move(g.bin));
    out.write(bytes.data(), std::streamsize(bytes.size()));
  }
};

}  // namespace

GltfBake restBake(const face::Character& face, face::TriangleMesh& rest) {
  rest = face::poseCharacter(face, {});
  GltfBake b;
  b.positions = toMetres(rest.positions);
  b.normals = unitNormals(rest.normals);
  b.triangles = rest.triangles;
  for (const glm::uvec3& t : rest.triangles) b.triangle_materials.push_back(triangleMaterial(rest, t));
  if (rest.corner_uvs.size() == 3 * rest.triangles.size()) b.corner_uvs = rest.corner_uvs;
  if (rest.triangle_surfaces.size() == rest.triangles.size())
    b.triangle_surfaces = rest.triangle_surfaces, b.surface_materials = rest.surface_materials;
  if (rest.vertex_colours.size() == rest.positions.size())
    for (const glm::vec4& c : rest.vertex_colours) b.colours.push_back(glm::mix(glm::vec3(1.f), glm::vec3(c), c.w));
  return b;
}

void splitAtUvSeams(GltfBake& b) {
  if (b.corner_uvs.empty()) return;
  std::map<std::pair<std::uint32_t, std::pair<float, float>>, std::uint32_t> made;
  std::vector<std::uint32_t> from;  // the original vertex of each new one
  for (std::size_t t = 0; t < b.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const glm::vec2 uv = b.corner_uvs[3 * t + c];
      auto [it, fresh] = made.emplace(std::make_pair(b.triangles[t][c], std::make_pair(uv.x, uv.y)), std::uint32_t(from.size()));
      if (fresh) from.push_back(b.triangles[t][c]), b.uvs.push_back(uv);
      b.triangles[t][c] = it->second;
    }
  auto remap = [&](const std::vector<glm::vec3>& old) {
    std::vector<glm::vec3> out(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) out[i] = old[from[i]];
    return out;
  };
  b.positions = remap(b.positions), b.normals = remap(b.normals);
  if (!b.colours.empty()) b.colours = remap(b.colours);
  for (GltfTarget& target : b.targets) {
    const std::set<std::uint32_t> moved(target.moved.begin(), target.moved.end());
    target.positions = remap(target.positions), target.normals = remap(target.normals);
    target.moved.clear();
    for (std::size_t i = 0; i < from.size(); ++i)
      if (moved.count(from[i])) target.moved.push_back(std::uint32_t(i));
  }
}

face::TriangleMesh posedMesh(const face::Character& face, const face::TriangleMesh& rest, const face::Pose& pose) {
  face::TriangleMesh m = face::poseCharacter(face, pose);
  if (m.positions.size() != rest.positions.size() || m.triangles != rest.triangles) {
    std::string names;
    for (const auto& [name, value] : pose) names += (names.empty() ? "" : ", ") + name;
    throw std::runtime_error("face model: the mesh topology changes with " + names + " (cannot be a morph target)");
  }
  return m;
}

GltfTarget meshTarget(const std::string& name, const face::TriangleMesh& a, const face::TriangleMesh& b) {
  GltfTarget t{name, toMetres(b.positions), unitNormals(b.normals), {}};
  const std::vector<glm::vec3> pa = toMetres(a.positions), na = unitNormals(a.normals);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    t.positions[i] -= pa[i];
    t.normals[i] -= na[i];
    if (glm::length(t.positions[i]) > kMovedMetres || glm::length(t.normals[i]) > kMovedNormal)
      t.moved.push_back(std::uint32_t(i));
    else
      t.positions[i] = t.normals[i] = glm::vec3(0.f);
  }
  return t;
}

std::unique_ptr<Exporter> gltfExporter() { return std::make_unique<GltfExporter>(); }

}  // namespace phonoscope::exporters::detail
