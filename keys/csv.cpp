// The plain CSV form of keys: "# name: value" metadata lines, a header row, one row a key.
#include "keys/keys.h"

#include "common/csv.h"
#include "common/text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>

namespace phonoscope::keys {

namespace {

// "# name: value" lines (anywhere; before the header they give the metadata) become blank
// lines, so that the CSV reader keeps the file's line numbers.
std::string withoutComments(const std::string& text, std::map<std::string, std::string>& meta) {
  std::string out;
  bool header_seen = false;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = common::trimmed(text.substr(start, end - start));
    if (!line.empty() && line[0] == '#') {
      const std::size_t colon = line.find(':');
      if (!header_seen && colon != std::string::npos)
        meta[common::trimmed(line.substr(1, colon - 1))] = common::trimmed(line.substr(colon + 1));
    } else {
      header_seen = header_seen || !line.empty();
      out.append(text, start, end - start);
    }
    if (end < text.size()) out += '\n';
    start = end + 1;
  }
  return out;
}

// What one point column pair holds: a name in this format, or nothing (a dropped dlib point).
struct PointColumns {
  std::string name;
  bool reference = false;
  int x = -1, y = -1;
};

std::string formatName(const std::string& column, Side side, const std::string& where) {
  try {
    if (column.rfind("dlib_", 0) == 0) return dlib68PointName(std::stoi(column.substr(5)));
    if (column.rfind("bs_ref_", 0) == 0) return brookeSummerfieldReferenceName(column.substr(7), side);
    if (column.rfind("bs_", 0) == 0) return brookeSummerfieldPointName(std::stoi(column.substr(3)), side);
  } catch (const std::logic_error&) {  // stoi: not a number
    throw std::runtime_error(where + "column " + column + ": no such point");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + "column " + column + ": " + e.what());
  }
  return column;
}

double parseNumber(const std::string& cell, const std::string& where) {
  char* end = nullptr;
  double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0') throw std::runtime_error(where + "'" + cell + "' is not a number");
  return v;  // non-finite values are reported by validation, naming the key
}

}  // namespace

KeySet keysFromCsv(const std::string& text, const std::string& origin, const CsvOptions& options) {
  std::map<std::string, std::string> meta;
  const std::vector<common::CsvRecord> records = common::csvRecords(withoutComments(text, meta), origin);
  const std::vector<std::string> header = records.empty() ? std::vector<std::string>{} : records[0].fields;
  auto at = [&](int n) { return origin + ": line " + std::to_string(n) + ": "; };
  if (std::find(header.begin(), header.end(), "frame") == header.end())
    throw std::runtime_error(origin + ": not a keys file: expected JSON, or CSV with a 'frame' column");
  common::requireUtf8(text, origin);  // names and the source go into JSON

  KeySet set;
  set.source = meta.count("source") ? meta["source"] : "";
  auto metaNumber = [&](const char* name, double fallback) {
    if (!meta.count(name)) return fallback;
    return parseNumber(meta[name], origin + ": # " + name + ": ");
  };
  set.fps = options.fps > 0 ? options.fps : metaNumber("fps", 0.0);
  if (set.fps <= 0) throw std::runtime_error(origin + ": no frame rate (add a line \"# fps: 25\")");
  auto metaSide = [&](const char* name, int given) {
    if (given > 0 || !meta.count(name)) return given;
    return int(common::parseWhole(meta[name], origin + ": # " + name, 1, (long long)kMaxCoordinate));
  };
  set.image_width = metaSide("image_width", options.image_width);
  set.image_height = metaSide("image_height", options.image_height);
  std::string units = !options.units.empty() ? options.units : meta.count("units") ? meta["units"] : "";
  Side side = Side::kRight;
  if (meta.count("bs_side")) {
    if (meta["bs_side"] != "right" && meta["bs_side"] != "left")
      throw std::runtime_error(origin + ": # bs_side must be right or left");
    side = meta["bs_side"] == "left" ? Side::kLeft : Side::kRight;
  }

  // Columns: frame, time_s, measures, then NAME_x / NAME_y pairs.
  int frame_col = -1, time_col = -1, width_col = -1, height_col = -1;
  std::map<std::string, PointColumns> points;
  std::string header_at = origin + ": header: ";
  auto measureUnits = [&](const std::string& u) {
    if (!units.empty() && units != u)
      throw std::runtime_error(header_at + "measure columns in " + u + " but units are " + units);
    units = u;
  };
  for (int c = 0; c < int(header.size()); ++c) {
    const std::string& h = header[c];
    std::string base = h.size() > 2 ? h.substr(0, h.size() - 2) : "";
    if (h == "frame") frame_col = c;
    else if (h == "time_s") time_col = c;
    else if (h == "width" || h == "width_mm" || h == "width_px") {
      width_col = c;
      if (h != "width") measureUnits(h.substr(6));
    } else if (h == "height" || h == "height_mm" || h == "height_px") {
      height_col = c;
      if (h != "height") measureUnits(h.substr(7));
    } else if (h.size() > 2 && (h.compare(h.size() - 2, 2, "_x") == 0 || h.compare(h.size() - 2, 2, "_y") == 0)) {
      PointColumns& p = points[base];
      int& slot = h.back() == 'x' ? p.x : p.y;
      if (slot >= 0) throw std::runtime_error(header_at + "column " + h + " appears twice");
      slot = c;
      p.name = formatName(base, side, header_at);
      p.reference = p.name.rfind("ref_", 0) == 0;
    } else {
      throw std::runtime_error(header_at + "unknown column '" + h + "'");
    }
  }
  for (const auto& [base, p] : points)
    if (p.x < 0 || p.y < 0)
      throw std::runtime_error(header_at + "point " + base + " needs both " + base + "_x and " + base + "_y");
  set.units = units.empty() ? "px" : units;

  for (std::size_t r = 1; r < records.size(); ++r) {
    const std::vector<std::string>& row = records[r].fields;
    const std::string where = at(records[r].line);
    if (row.size() != header.size())
      throw std::runtime_error(where + std::to_string(row.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    double frame = parseNumber(row[frame_col], where + "frame ");
    if (!(std::abs(frame) < 1e9) || frame != std::floor(frame)) throw std::runtime_error(where + "frame '" + row[frame_col] + "' is not an integer");
    MouthKey key;
    key.frame = int(frame);
    key.time_s = time_col >= 0 && !row[time_col].empty() ? parseNumber(row[time_col], where + "time_s ")
                                                         : key.frame / set.fps;
    if (width_col >= 0 && !row[width_col].empty()) key.width = parseNumber(row[width_col], where + "width ");
    if (height_col >= 0 && !row[height_col].empty()) key.height = parseNumber(row[height_col], where + "height ");
    for (const auto& [base, p] : points) {
      bool has_x = !row[p.x].empty(), has_y = !row[p.y].empty();
      if (has_x != has_y) throw std::runtime_error(where + "point " + base + " has only one coordinate");
      if (!has_x || p.name.empty()) continue;
      Eigen::Vector2d v(parseNumber(row[p.x], where + base + "_x "), parseNumber(row[p.y], where + base + "_y "));
      NamedPoints& group = p.reference ? key.reference : key.points;
      if (group.count(p.name) && (group[p.name] - v).norm() > 1e-6)
        throw std::runtime_error(where + "columns give two different positions for point " + p.name);
      group[p.name] = v;
    }
    deriveAliases(key);
    set.keys.push_back(std::move(key));
  }
  validateKeys(set, origin);
  return set;
}

std::string keysCsvText(const KeySet& set) {
  validateKeys(set, set.source.empty() ? "keys" : set.source);
  auto number = [](double v, double per_unit) { return nlohmann::json(std::round(v * per_unit) / per_unit).dump(); };
  std::set<std::string, decltype(&naturalLess)> point_names(&naturalLess), ref_names(&naturalLess);
  bool width = false, height = false;
  for (const MouthKey& key : set.keys) {
    for (const auto& [name, p] : key.points)
      if (!pointAliases().count(name) || !key.points.count(pointAliases().at(name))) point_names.insert(name);
    for (const auto& [name, p] : key.reference) ref_names.insert(name);
    width |= bool(key.width);
    height |= bool(key.height);
  }
  std::ostringstream out;
  out << "# fps: " << nlohmann::json(set.fps).dump() << "\n";
  if (set.image_width > 0) out << "# image_width: " << set.image_width << "\n# image_height: " << set.image_height << "\n";
  out << "# units: " << set.units << "\n";
  if (!set.source.empty()) out << "# source: " << set.source << "\n";
  out << "frame,time_s";
  if (width) out << ",width";
  if (height) out << ",height";
  for (const auto* names : {&point_names, &ref_names})
    for (const std::string& n : *names) out << "," << n << "_x," << n << "_y";
  out << "\n";
  for (const MouthKey& key : set.keys) {
    out << key.frame << "," << number(key.time_s, 1e6);
    if (width) out << "," << (key.width ? number(*key.width, 1e3) : "");
    if (height) out << "," << (key.height ? number(*key.height, 1e3) : "");
    for (auto [names, group] : {std::pair{&point_names, &key.points}, std::pair{&ref_names, &key.reference}})
      for (const std::string& n : *names) {
        auto it = group->find(n);
        if (it == group->end()) out << ",,";
        else out << "," << number(it->second.x(), 1e3) << "," << number(it->second.y(), 1e3);
      }
    out << "\n";
  }
  return out.str();
}

}  // namespace phonoscope::keys
