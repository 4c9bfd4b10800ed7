// The character file (face/character.h): written after rigging, read by every command
// that takes --character.
#include "face/character.h"

#include "common/text.h"
#include "face/detail/mouth_cut.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace phonoscope::face {

namespace {

using nlohmann::json;

json vec(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

std::string meshDigest(const TriangleMesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  add(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  add(mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

namespace {

json fitJson(const CharacterFit& fit) {
  json landmarks = json::object();
  for (const auto& [name, f] : fit.landmarks) {
    landmarks[name] = {{"head", vec(f.head)}, {"face_mm", vec(f.face)}, {"bend_mm", f.bend_mm}};
    if (std::isfinite(f.image_px)) landmarks[name]["image_px"] = f.image_px;
  }
  return {{"landmarks_from", fit.landmarks_from}, {"landmarks", landmarks},
          {"mean_bend_mm", fit.mean_bend_mm},   {"worst_bend_mm", fit.worst_bend_mm},
          {"worst", fit.worst},                 {"lip_vertices", fit.lip_vertices},
          {"lip_rms_mm", fit.lip_rms_mm},       {"lip_max_mm", fit.lip_max_mm}};
}

Vec3 vecOf(const json& j, const std::string& where);

// The fit as characterToJson writes it (what `rig` reported).
CharacterFit fitOf(const json& j, const std::string& where) {
  CharacterFit fit;
  fit.landmarks_from = j.at("landmarks_from").get<std::string>();
  for (const auto& [name, f] : j.at("landmarks").items()) {
    LandmarkFit& l = fit.landmarks[name];
    l.head = vecOf(f.at("head"), where + ": " + name);
    l.face = vecOf(f.at("face_mm"), where + ": " + name);
    l.bend_mm = f.at("bend_mm").get<double>();
    if (f.contains("image_px")) l.image_px = f["image_px"].get<double>();
  }
  fit.mean_bend_mm = j.at("mean_bend_mm").get<double>(), fit.worst_bend_mm = j.at("worst_bend_mm").get<double>();
  fit.worst = j.at("worst").get<std::string>();
  fit.lip_vertices = j.at("lip_vertices").get<int>();
  fit.lip_rms_mm = j.at("lip_rms_mm").get<double>(), fit.lip_max_mm = j.at("lip_max_mm").get<double>();
  return fit;
}

BoundVertex boundVertex(const json& row, std::size_t vertices, const std::string& where) {
  if (!row.is_array() || row.size() != 8) throw std::runtime_error(where + ": expected [vertex,patch,u,v,ox,oy,oz,share]");
  for (const json& x : row)
    if (!x.is_number()) throw std::runtime_error(where + ": expected numbers");
  BoundVertex b;
  const double vertex = row[0].get<double>(), patch = row[1].get<double>();
  b.u = row[2], b.v = row[3], b.offset = Vec3(row[4].get<double>(), row[5].get<double>(), row[6].get<double>());
  b.share = row[7];
  if (!(vertex >= 0 && vertex < double(vertices)) || vertex != std::floor(vertex))
    throw std::runtime_error(where + ": vertex out of the mesh's range");
  if (!(patch == 0 || patch == 1 || patch == 2 || patch == 3)) throw std::runtime_error(where + ": patch must be 0..3");
  if (!(b.u >= 0 && b.u <= 1 && b.v >= 0 && b.v <= 1)) throw std::runtime_error(where + ": u and v must be in 0..1");
  if (!(b.share > 0 && b.share <= 1) || !b.offset.allFinite())
    throw std::runtime_error(where + ": share must be in (0, 1] and the offset finite");
  b.vertex = static_cast<unsigned>(vertex), b.patch = static_cast<int>(patch);
  return b;
}

Vec3 vecOf(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw std::runtime_error(where + ": expected [x,y,z]");
  Vec3 p(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!p.allFinite()) throw std::runtime_error(where + ": not finite");
  return p;
}

// The cut that opened the head's touching lips, when rigging made one, applied to its mesh.
void readMouthCut(const json& j, const std::string& path, Character& c) {
  if (!j.contains("mouth_cut")) return;
  const json& cut = j["mouth_cut"];
  c.mouth_cut.vertices = cut.at("vertices").get<std::vector<unsigned>>();
  c.mouth_cut.triangles = cut.at("triangles").get<std::vector<unsigned>>();
  try {
    cutMouth(c.head, c.mouth_cut);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": mouth_cut: " + e.what());
  }
}

// The head's mesh named by the file, in the face frame, checked against its digest.
void readHead(const json& j, const std::string& path, Character& c) {
  if (!j.value("mesh", json()).is_string()) throw std::runtime_error(path + ": \"mesh\" must be a file name or null");
  c.mesh_file = j["mesh"].get<std::string>();
  const std::filesystem::path mesh = std::filesystem::path(path).parent_path() / c.mesh_file;
  c.head = readHeadMesh(mesh.string());
  c.mesh_digest = meshDigest(c.head);
  if (j.value("mesh_digest", "") != c.mesh_digest)
    throw std::runtime_error(path + ": " + mesh.string() + " has changed since it was rigged; rig it again");
  const json& to = j.at("to_face");
  c.to_face.scale = to.at("scale").get<double>();
  c.to_face.shift = vecOf(to.at("shift"), path + ": to_face.shift");
  if (!(c.to_face.scale > 0) || !std::isfinite(c.to_face.scale)) throw std::runtime_error(path + ": to_face.scale must be positive");
  for (auto& p : c.head.positions) {
    const Vec3 q = c.to_face(Vec3(p.x, p.y, p.z));
    p = glm::vec3(q.x(), q.y(), q.z());
  }
  readMouthCut(j, path, c);
  computeNormals(c.head);
  const json& rows = j.at("lip_binding");
  if (!rows.is_array()) throw std::runtime_error(path + ": \"lip_binding\" must be an array");
  for (std::size_t k = 0; k < rows.size(); ++k)
    c.lips.push_back(boundVertex(rows[k], c.head.positions.size(), path + ": lip_binding[" + std::to_string(k) + "]"));
  c.fit = fitOf(j.at("fit"), path + ": fit");
  c.added_teeth = j.at("added").at("teeth").get<bool>();
  c.added_cavity = j.at("added").at("cavity").get<bool>();
}

}  // namespace

std::string characterToJson(const Character& c, const std::string& mesh_file) {
  json j = {{"format", "phonoscope-character"}, {"version", 1}};
  j["rig"] = json::parse(rigToJson(c.rig));
  if (c.builtin) {
    j["mesh"] = nullptr;
    return j.dump(1) + "\n";
  }
  j["mesh"] = mesh_file;
  j["mesh_digest"] = c.mesh_digest;
  j["to_face"] = {{"scale", c.to_face.scale}, {"shift", vec(c.to_face.shift)}};
  j["added"] = {{"teeth", c.added_teeth}, {"cavity", c.added_cavity}};
  j["fit"] = fitJson(c.fit);
  json rows = json::array();
  for (const BoundVertex& b : c.lips)
    rows.push_back({b.vertex, b.patch, b.u, b.v, b.offset.x(), b.offset.y(), b.offset.z(), b.share});
  j["lip_binding"] = rows;
  if (!c.mouth_cut.empty()) j["mouth_cut"] = {{"vertices", c.mouth_cut.vertices}, {"triangles", c.mouth_cut.triangles}};
  return j.dump(1) + "\n";
}

std::map<std::string, Vec3> readLandmarks(const std::string& path) {
  common::requireReadableFile(path, "landmarks file");
  std::map<std::string, Vec3> out;
  try {
    const json j = json::parse(common::readTextFile(path, "landmarks file"));
    const json& points = j.at("landmarks");
    if (!points.is_object()) throw std::runtime_error(path + ": \"landmarks\" must be an object of NAME: [x,y,z]");
    static const std::map<std::string, Vec3> known = defaultRig().landmarks;
    for (const auto& [name, p] : points.items()) {
      if (!known.count(name)) {
        std::string names;
        for (const auto& entry : known) names += (names.empty() ? "" : ", ") + entry.first;
        throw std::runtime_error(path + ": '" + name + "' is not a rig landmark (" + names + ")");
      }
      out[name] = vecOf(p, path + ": " + name);
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": bad landmarks file (" + e.what() + ")");
  }
  return out;
}

Character readCharacter(const std::string& path) {
  common::requireReadableFile(path, "character");
  const std::string text = common::readTextFile(path, "character");
  Character c;
  try {
    const json j = json::parse(text);
    if (!j.is_object() || j.value("format", "") != "phonoscope-character")
      throw std::runtime_error(path + ": not a character file (\"format\": \"phonoscope-character\")");
    if (j.value("version", 0) != 1) throw std::runtime_error(path + ": character file version must be 1");
    c.rig = rigFromJson(j.at("rig").dump(), path);
    if (j.at("mesh").is_null()) {
      c.builtin = defaultFace();
      c.builtin->rig = c.rig;
      bindHead(c.builtin->head, c.rig);
      return c;
    }
    readHead(j, path, c);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": bad character file (" + e.what() + ")");
  }
  bindCharacter(c);
  return c;
}

}  // namespace phonoscope::face
