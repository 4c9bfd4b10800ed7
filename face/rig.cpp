#include "face/rig.h"

#include "common/text.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::face {

using nlohmann::json;

std::vector<std::string> Rig::parameters() const {
  std::vector<std::string> names = {"jaw"};
  auto use = [&](const std::string& p) {
    if (std::find(names.begin(), names.end(), p) == names.end()) names.push_back(p);
  };
  for (const auto& m : linear) use(m.parameter);
  for (const auto& m : sphincters) use(m.parameter);
  for (const auto& m : sheets) use(m.parameter);
  use("blink");
  use("pupil");
  use("tongue_tip_up");
  use("tongue_out");
  return names;
}

std::vector<double> parameterVector(const Rig& rig, const std::map<std::string, double>& pose) {
  std::vector<std::string> names = rig.parameters();
  std::vector<double> values(names.size(), 0.0);
  for (const auto& [name, value] : pose) {
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("unknown parameter '" + name + "'");
    if (!std::isfinite(value) || value < 0 || value > 1)
      throw std::runtime_error("parameter '" + name + "' = " + std::to_string(value) +
                               " is outside 0..1");
    values[it - names.begin()] = value;
  }
  return values;
}

// ---- JSON ----------------------------------------------------------------------------

namespace {

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// Reads fields with the path of the field in error messages.
struct Reader {
  std::string source;
  Vec3 vec(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
        !j[2].is_number())
      fail(where, "expected [x, y, z]");
    Vec3 v{j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
    if (!v.allFinite()) fail(where, "not finite");
    return v;
  }
  double number(const json& j, const char* key, const std::string& where, double lo,
                double hi) const {
    if (!j.contains(key) || !j[key].is_number()) fail(where + "." + key, "missing number");
    double x = j[key].get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(where + "." + key, "value " + std::to_string(x) + " out of range");
    return x;
  }
  std::string text(const json& j, const char* key, const std::string& where) const {
    if (!j.contains(key) || !j[key].is_string()) fail(where + "." + key, "missing string");
    return j[key].get<std::string>();
  }
  // The string under `key`, `fallback` when there is none; fails for another type.
  std::string text(const json& j, const char* key, const std::string& where, const std::string& fallback) const {
    return j.is_object() && j.contains(key) ? text(j, key, where) : fallback;
  }
  // j[key] when j is an object holding it, else null (whose reader then says what is
  // missing): json::value would throw its own type_error for a j that is not an object.
  static json member(const json& j, const char* key) { return j.is_object() && j.contains(key) ? j[key] : json(); }
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(source + ": " + where + ": " + what);
  }
};

}  // namespace

std::string rigToJson(const Rig& rig) {
  json j;
  for (const auto& m : rig.linear)
    j["linear"].push_back({{"name", m.name}, {"parameter", m.parameter},
                           {"attachment", vec(m.attachment)}, {"insertion", vec(m.insertion)},
                           {"zone_deg", m.zone_deg}, {"fall_start", m.fall_start},
                           {"fall_finish", m.fall_finish}, {"spring", m.spring},
                           {"elasticity", m.elasticity}, {"max_contraction", m.max_contraction}});
  for (const auto& m : rig.sphincters)
    j["sphincter"].push_back({{"name", m.name}, {"parameter", m.parameter},
                              {"centre", vec(m.centre)}, {"axis_x", vec(m.axis_x)},
                              {"axis_y", vec(m.axis_y)}, {"semi_x", m.semi_x},
                              {"semi_y", m.semi_y}, {"spring", m.spring}});
  for (const auto& m : rig.sheets)
    j["sheet"].push_back({{"name", m.name}, {"parameter", m.parameter},
                          {"attachment", vec(m.attachment)}, {"insertion", vec(m.insertion)},
                          {"half_width", m.half_width}, {"end_extension", m.end_extension},
                          {"spring", m.spring}, {"max_contraction", m.max_contraction}});
  j["jaw"] = {{"joint_l", vec(rig.jaw.joint_l)}, {"joint_r", vec(rig.jaw.joint_r)},
              {"max_deg", rig.jaw.max_deg}, {"blend_mm", rig.jaw.blend_mm},
              {"chin_y", rig.jaw.chin_y}};
  j["protrusion"] = {{"gain", rig.protrusion.gain}, {"centre", vec(rig.protrusion.centre)},
                     {"radius_x", rig.protrusion.radius_x}, {"radius_y", rig.protrusion.radius_y}};
  json lips;
  for (size_t i = 0; i < rig.lips.control.size(); ++i)
    lips["control"].push_back({{"position", vec(rig.lips.control[i])},
                               {"jaw_weight", rig.lip_jaw_weight[i]},
                               {"protrusion_weight", rig.lip_protrusion_weight[i]}});
  for (const auto& p : rig.lips.patches) lips["patches"].push_back(p);
  lips["corner_l"] = rig.corner_l;
  lips["corner_r"] = rig.corner_r;
  j["lips"] = lips;
  for (const auto& [name, p] : rig.landmarks) j["landmarks"][name] = vec(p);
  return j.dump(1);
}

namespace {

// The array under `key`, or an empty one.
json items(const json& j, const char* key) { return j.contains(key) && j[key].is_array() ? j[key] : json::array(); }

std::string indexed(const char* what, int n) { return std::string(what) + "[" + std::to_string(n) + "]"; }

void readLinear(const Reader& r, const json& j, std::vector<LinearMuscle>& out) {
  int n = 0;
  for (const auto& m : items(j, "linear")) {
    const std::string w = indexed("linear", n++);
    LinearMuscle x;
    x.name = r.text(m, "name", w);
    x.parameter = r.text(m, "parameter", w, x.name);
    x.attachment = r.vec(Reader::member(m, "attachment"), w + ".attachment");
    x.insertion = r.vec(Reader::member(m, "insertion"), w + ".insertion");
    x.zone_deg = r.number(m, "zone_deg", w, 1e-6, 180);
    x.fall_start = r.number(m, "fall_start", w, 1e-6, 1e4);
    x.fall_finish = r.number(m, "fall_finish", w, x.fall_start + 1e-6, 1e4);
    x.spring = r.number(m, "spring", w, 0, 1);
    x.elasticity = r.number(m, "elasticity", w, 1, 100);
    x.max_contraction = r.number(m, "max_contraction", w, 0, 1e3);
    out.push_back(x);
  }
}

void readSphincters(const Reader& r, const json& j, std::vector<SphincterMuscle>& out) {
  int n = 0;
  for (const auto& m : items(j, "sphincter")) {
    const std::string w = indexed("sphincter", n++);
    SphincterMuscle x;
    x.name = r.text(m, "name", w);
    x.parameter = r.text(m, "parameter", w, x.name);
    x.centre = r.vec(Reader::member(m, "centre"), w + ".centre");
    x.axis_x = r.vec(Reader::member(m, "axis_x"), w + ".axis_x").normalized();
    x.axis_y = r.vec(Reader::member(m, "axis_y"), w + ".axis_y").normalized();
    x.semi_x = r.number(m, "semi_x", w, 1e-6, 1e4);
    x.semi_y = r.number(m, "semi_y", w, 1e-6, 1e4);
    x.spring = r.number(m, "spring", w, 0, 1);
    out.push_back(x);
  }
}

void readSheets(const Reader& r, const json& j, std::vector<SheetMuscle>& out) {
  int n = 0;
  for (const auto& m : items(j, "sheet")) {
    const std::string w = indexed("sheet", n++);
    SheetMuscle x;
    x.name = r.text(m, "name", w);
    x.parameter = r.text(m, "parameter", w, x.name);
    x.attachment = r.vec(Reader::member(m, "attachment"), w + ".attachment");
    x.insertion = r.vec(Reader::member(m, "insertion"), w + ".insertion");
    x.half_width = r.number(m, "half_width", w, 1e-6, 1e4);
    x.end_extension = r.number(m, "end_extension", w, 1e-6, 1e4);
    x.spring = r.number(m, "spring", w, 0, 1);
    x.max_contraction = r.number(m, "max_contraction", w, 0, 1e3);
    out.push_back(x);
  }
}

Jaw readJaw(const Reader& r, const json& j) {
  if (!j.contains("jaw") || !j["jaw"].is_object()) r.fail("jaw", "missing");
  const json& jaw = j["jaw"];
  Jaw x;
  x.joint_l = r.vec(Reader::member(jaw, "joint_l"), "jaw.joint_l");
  x.joint_r = r.vec(Reader::member(jaw, "joint_r"), "jaw.joint_r");
  if ((x.joint_l - x.joint_r).norm() < 1e-6) r.fail("jaw", "joints coincide");
  x.max_deg = r.number(jaw, "max_deg", "jaw", 0, 60);
  x.blend_mm = r.number(jaw, "blend_mm", "jaw", 1e-3, 1e3);
  x.chin_y = r.number(jaw, "chin_y", "jaw", -1e4, 1e4);
  return x;
}

// Optional: the defaults when absent.
Protrusion readProtrusion(const Reader& r, const json& j) {
  Protrusion x;
  if (!j.contains("protrusion")) return x;
  const json& p = j["protrusion"];
  x.gain = r.number(p, "gain", "protrusion", 0, 10);
  x.centre = r.vec(Reader::member(p, "centre"), "protrusion.centre");
  x.radius_x = r.number(p, "radius_x", "protrusion", 1e-3, 1e4);
  x.radius_y = r.number(p, "radius_y", "protrusion", 1e-3, 1e4);
  return x;
}

// The lip control points with their weights, the four patches' indices and the corners.
void readLips(const Reader& r, const json& j, Rig& rig) {
  if (!j.contains("lips") || !j["lips"].is_object()) r.fail("lips", "missing");
  const json& lips = j["lips"];
  int n = 0;
  for (const auto& c : items(lips, "control")) {
    const std::string w = indexed("lips.control", n++);
    rig.lips.control.push_back(r.vec(Reader::member(c, "position"), w + ".position"));
    rig.lip_jaw_weight.push_back(r.number(c, "jaw_weight", w, 0, 1));
    rig.lip_protrusion_weight.push_back(r.number(c, "protrusion_weight", w, 0, 1));
  }
  const int count = static_cast<int>(rig.lips.control.size());
  const json patches = items(lips, "patches");
  if (patches.size() != 4) r.fail("lips.patches", "expected 4 patches of 16 control indices");
  for (int p = 0; p < 4; ++p) {
    if (!patches[p].is_array() || patches[p].size() != 16)
      r.fail(indexed("lips.patches", p), "expected 16 control indices");
    for (int k = 0; k < 16; ++k) {
      const json& e = patches[p][k];
      if (!e.is_number_integer() || e.get<int>() < 0 || e.get<int>() >= count)
        r.fail(indexed("lips.patches", p), "control index out of range");
      rig.lips.patches[p][k] = e.get<int>();
    }
  }
  for (const char* key : {"corner_l", "corner_r"}) {
    if (!lips.contains(key) || !lips[key].is_number_integer() || lips[key].get<int>() < 0 ||
        lips[key].get<int>() >= count)
      r.fail(std::string("lips.") + key, "missing or out of range");
  }
  rig.corner_l = lips["corner_l"].get<int>();
  rig.corner_r = lips["corner_r"].get<int>();
}

std::map<std::string, Vec3> readLandmarks(const Reader& r, const json& j) {
  std::map<std::string, Vec3> out;
  if (j.contains("landmarks") && j["landmarks"].is_object())
    for (const auto& [name, p] : j["landmarks"].items()) out[name] = r.vec(p, "landmarks." + name);
  return out;
}

json parseObject(const Reader& r, const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {  // its message quotes the bytes, which may not be text
    throw std::runtime_error(r.source + ": not a JSON rig (syntax error at byte " + std::to_string(e.byte) + ")");
  } catch (const json::out_of_range&) {  // a number such as 1e999
    throw std::runtime_error(r.source + ": not a JSON rig (a number past the range of a double)");
  }
  if (!j.is_object()) throw std::runtime_error(r.source + ": not a JSON rig (expected an object)");
  return j;
}

}  // namespace

Rig rigFromJson(const std::string& text, const std::string& source) {
  const Reader r{source};
  const json j = parseObject(r, text);
  Rig rig;
  readLinear(r, j, rig.linear);
  readSphincters(r, j, rig.sphincters);
  readSheets(r, j, rig.sheets);
  rig.jaw = readJaw(r, j);
  rig.protrusion = readProtrusion(r, j);
  readLips(r, j, rig);
  rig.landmarks = readLandmarks(r, j);
  return rig;
}

Rig readRig(const std::string& path) {
  common::requireReadableFile(path, "rig");
  return rigFromJson(common::readTextFile(path, "rig"), path);
}

// ---- Placing the rig on another face -------------------------------------------------

namespace {

// Thin-plate spline in 3D: f(p) = A p + b + sum_i w_i |p - c_i|.
struct Warp {
  std::vector<Vec3> centres;
  Eigen::MatrixXd weights;  // (n + 4) x 3
  double scale = 1;
  Vec3 operator()(const Vec3& p) const {
    const int n = static_cast<int>(centres.size());
    Vec3 out = weights.row(n).transpose();
    for (int k = 0; k < 3; ++k) out += weights.row(n + 1 + k).transpose() * p[k];
    for (int i = 0; i < n; ++i) out += weights.row(i).transpose() * (p - centres[i]).norm();
    return out;
  }
};

Warp fitWarp(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  const int n = static_cast<int>(from.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + 4, n + 4), b = Eigen::MatrixXd::Zero(n + 4, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) a(i, k) = (from[i] - from[k]).norm();
    a(i, n) = a(n, i) = 1;
    for (int d = 0; d < 3; ++d) a(i, n + 1 + d) = a(n + 1 + d, i) = from[i][d];
    b.row(i) = to[i].transpose();
  }
  Warp w;
  w.centres = from;
  w.weights = a.colPivHouseholderQr().solve(b);
  // Mean scale: ratio of the spreads of the two landmark sets.
  Vec3 cf = Vec3::Zero(), ct = Vec3::Zero();
  for (int i = 0; i < n; ++i) cf += from[i] / n, ct += to[i] / n;
  double sf = 0, st = 0;
  for (int i = 0; i < n; ++i) sf += (from[i] - cf).norm(), st += (to[i] - ct).norm();
  w.scale = st / sf;
  return w;
}

}  // namespace

Rig placeRig(const Rig& rig, const std::map<std::string, Vec3>& target) {
  std::vector<Vec3> from, to;
  for (const auto& [name, p] : target) {
    auto it = rig.landmarks.find(name);
    if (it == rig.landmarks.end()) throw std::runtime_error("landmark '" + name + "' is not in the rig");
    if (!p.allFinite()) throw std::runtime_error("landmark '" + name + "' is not finite");
    from.push_back(it->second);
    to.push_back(p);
  }
  if (from.size() < 5)
    throw std::runtime_error("placing a rig needs at least 5 landmarks, got " +
                             std::to_string(from.size()));
  Warp warp = fitWarp(from, to);
  const double s = warp.scale;
  Rig out = rig;
  for (auto& m : out.linear) {
    m.attachment = warp(m.attachment);
    m.insertion = warp(m.insertion);
    m.fall_start *= s, m.fall_finish *= s, m.max_contraction *= s;
  }
  for (auto& m : out.sphincters) {
    m.centre = warp(m.centre);
    m.semi_x *= s, m.semi_y *= s;
  }
  for (auto& m : out.sheets) {
    m.attachment = warp(m.attachment);
    m.insertion = warp(m.insertion);
    m.half_width *= s, m.end_extension *= s, m.max_contraction *= s;
  }
  out.jaw.joint_l = warp(out.jaw.joint_l);
  out.jaw.joint_r = warp(out.jaw.joint_r);
  out.jaw.blend_mm *= s;
  out.jaw.chin_y = warp(Vec3{0, rig.jaw.chin_y, rig.landmarks.count("menton") ? rig.landmarks.at("menton").z() : 0}).y();
  out.protrusion.centre = warp(out.protrusion.centre);
  out.protrusion.radius_x *= s, out.protrusion.radius_y *= s;
  for (auto& c : out.lips.control) c = warp(c);
  for (auto& [name, p] : out.landmarks) p = warp(p);
  return out;
}

}  // namespace phonoscope::face
