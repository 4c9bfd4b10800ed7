// The batch manifest: CSV or JSON lines rows checked into clip requests, and shards.
#include "batch/batch.h"

#include "common/csv.h"
#include "common/text.h"
#include "face/identity.h"
#include "image/image.h"
#include "recognition/align.h"
#include "render/render.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace phonoscope::batch {
namespace {

const std::vector<std::string>& columnNames() {
  static const std::vector<std::string> names{
      "id",  "audio",  "transcript", "video", "view",       "size",      "fps",     "silent",
      "caption", "speed", "mouth_crop", "shading", "background", "identity", "variation", "character"};
  return names;
}

bool isColumn(const std::string& name) {
  const auto& names = columnNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string columnList() {
  std::string list;
  for (const std::string& n : columnNames()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

using common::trimmed;

std::string lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A row's fields by column name, before checking.
using Fields = std::map<std::string, std::string>;

struct RawRow {
  int line = 0;
  Fields fields;
  std::string error;  // the row could not be read
};

std::vector<RawRow> csvRows(const std::string& text, const std::string& name) {
  const std::vector<common::CsvRecord> records = common::csvRecords(text, name);
  if (records.empty()) throw std::runtime_error(name + ": no header line (columns: " + columnList() + ")");
  std::vector<std::string> header;
  for (const std::string& h : records[0].fields) {
    common::requireUtf8(h, name + ": the header");
    const std::string column = lower(trimmed(h));
    if (!isColumn(column))
      throw std::runtime_error(name + ": unknown column '" + h + "' (columns: " + columnList() + ")");
    if (std::find(header.begin(), header.end(), column) != header.end())
      throw std::runtime_error(name + ": column '" + column + "' given twice");
    header.push_back(column);
  }
  if (std::find(header.begin(), header.end(), "audio") == header.end())
    throw std::runtime_error(name + ": no audio column (columns: " + columnList() + ")");
  std::vector<RawRow> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    RawRow row;
    row.line = records[r].line;
    const auto& fields = records[r].fields;
    if (fields.size() != header.size())
      row.error = std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size());
    else
      for (std::size_t c = 0; c < header.size(); ++c) row.fields[header[c]] = fields[c];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string jsonValueText(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return "";
  if (value.is_number() || value.is_boolean()) return value.dump();
  throw std::runtime_error("a string, number, boolean or null");
}

std::vector<RawRow> jsonLinesRows(const std::string& text) {
  std::vector<RawRow> rows;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (trimmed(line).empty()) continue;
    RawRow row;
    row.line = number;
    nlohmann::json object = nlohmann::json::parse(line, nullptr, false);
    if (!object.is_object()) {
      row.error = "not a JSON object";
    } else {
      for (const auto& [key, value] : object.items()) {
        if (!isColumn(key)) {
          row.error = "unknown key '" + key + "' (keys: " + columnList() + ")";
          break;
        }
        try {
          row.fields[key] = trimmed(jsonValueText(value));
        } catch (const std::runtime_error& e) {
          row.error = key + ": give " + std::string(e.what());
          break;
        }
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

bool isJsonLines(const std::string& path, const std::string& text) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".jsonl" || ext == ".ndjson" || ext == ".json") return true;
  if (ext == ".csv") return false;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '{';
}

std::string fieldOf(const Fields& fields, const std::string& column) {
  auto it = fields.find(column);
  return it == fields.end() ? "" : it->second;
}

double numberIn(const std::string& column, const std::string& text, double low, double high,
                bool lowOpen, const std::string& range) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  const bool whole = !text.empty() && end == text.c_str() + text.size();
  if (!whole || !std::isfinite(x) || x > high || x < low || (lowOpen && x == low))
    throw std::runtime_error(column + " '" + text + "': give a number in " + range);
  return x;
}

// A seed column: empty is 0; "identity 'x' is not a whole number in 0..N" otherwise.
std::uint64_t seedIn(const std::string& column, const std::string& text) {
  return text.empty() ? 0 : std::uint64_t(common::parseWhole(text, column, 0, face::kMaxSeed));
}

bool yesNo(const std::string& column, const std::string& text) {
  const std::string t = lower(text);
  if (t.empty() || t == "false" || t == "no" || t == "0") return false;
  if (t == "true" || t == "yes" || t == "1") return true;
  throw std::runtime_error(column + " '" + text + "': give true or false");
}

bool safeId(const std::string& id) {
  return !id.empty() && id.size() <= 100 && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}

// Where a row's files may be: the manifest's folder and the allowed ones, links resolved.
struct InputFolders {
  fs::path manifest;                // the manifest's folder, as named
  std::vector<fs::path> canonical;  // it and the allowed folders, links resolved
};

InputFolders inputFolders(const std::string& manifest, const ManifestOptions& options) {
  InputFolders folders;
  folders.manifest = fs::absolute(options.folder.empty() ? fs::absolute(manifest).parent_path() : options.folder);
  folders.canonical.push_back(fs::canonical(folders.manifest));
  for (const fs::path& allowed : options.input_folders) {
    std::error_code error;
    const fs::path real = fs::canonical(allowed, error);
    if (error || !fs::is_directory(real))
      throw std::runtime_error(allowed.string() + ": the folder --allow-inputs-under names does not exist");
    folders.canonical.push_back(real);
  }
  return folders;
}

bool isInside(const fs::path& path, const fs::path& folder) {
  return std::mismatch(folder.begin(), folder.end(), path.begin(), path.end()).first == folder.end();
}

// A file a row names: no NUL in its name, relative to the manifest's folder, readable, and,
// its links resolved, inside one of the input folders. Named in messages as the manifest wrote it.
fs::path inputFile(const InputFolders& folders, const std::string& written, const std::string& what) {
  // The system would read the name only up to the NUL: another file than the one named.
  if (written.find('\0') != std::string::npos) throw std::runtime_error(what + ": the name holds a NUL byte");
  const fs::path path =
      fs::absolute(fs::path(written).is_absolute() ? fs::path(written) : folders.manifest / written).lexically_normal();
  try {
    common::requireReadableFile(path.string(), what);
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    throw std::runtime_error(written + message.substr(path.string().size()));
  }
  const fs::path real = fs::canonical(path);
  for (const fs::path& folder : folders.canonical)
    if (isInside(real, folder)) return path;
  throw std::runtime_error(written + ": " + what + " outside the manifest's folder (--allow-inputs-under allows a folder)");
}

// A transcript column names a text file (one word ending in .txt, relative to the manifest)
// or is the text itself.
std::string transcriptText(const InputFolders& folders, const std::string& value) {
  const bool fileName = value.find_first_of(" \t\n") == std::string::npos && lower(fs::path(value).extension().string()) == ".txt";
  if (!fileName) return value;
  const fs::path file = inputFile(folders, value, "transcript file");
  const std::string text = trimmed(common::readTextFile(file.string(), "transcript"));
  common::requireUtf8(text, value);
  return text;
}

void checkRenderOptions(const ClipRequest& clip) {
  render::RenderOptions o;
  o.view = render::parseView(clip.view);
  const glm::ivec2 size = render::parseSize(clip.size, "size");
  o.width = size.x, o.height = size.y;
  try {
    o.shading = render::parseShading(clip.shading);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("shading: " + std::string(e.what()));
  }
  try {
    if (!clip.background.empty()) o.background = render::parseColour(clip.background);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("background: " + std::string(e.what()));
  }
  render::validate(o);
  if (size.x % 2 || size.y % 2)
    throw std::runtime_error("size " + clip.size + ": video needs an even width and height");
  if (clip.mouth_crop.empty()) return;
  const glm::ivec2 crop = render::parseSize(clip.mouth_crop, "mouth_crop");
  if (crop.x % 2 || crop.y % 2)
    throw std::runtime_error("mouth_crop " + clip.mouth_crop + ": video needs an even width and height");
  if (crop.x > size.x || crop.y > size.y)
    throw std::runtime_error("mouth_crop " + clip.mouth_crop + " is larger than the frame (" + clip.size + ")");
}

std::string rowId(int number, const Fields& fields) {
  std::string id = fieldOf(fields, "id");
  if (id.empty()) {
    char text[16];
    std::snprintf(text, sizeof text, "%04d", number);
    id = text;
  } else if (!safeId(id)) {
    throw std::runtime_error("id '" + id + "': use up to 100 letters, digits, '-' and '_'");
  }
  return id;
}

// The row's sources: audio, and a transcript or a video (or both).
void readSources(const Fields& fields, const InputFolders& folders, ClipRequest& clip) {
  clip.audio = fieldOf(fields, "audio");
  if (clip.audio.empty()) throw std::runtime_error("no audio");
  clip.audio_path = inputFile(folders, clip.audio, "audio");
  const std::string transcript = fieldOf(fields, "transcript");
  clip.video = fieldOf(fields, "video");
  if (transcript.empty() && clip.video.empty()) throw std::runtime_error("give a transcript or a video");
  if (!transcript.empty()) {
    clip.transcript = transcriptText(folders, transcript);
    if (recognition::transcriptWords(clip.transcript, "transcript").empty())
      throw std::runtime_error("transcript '" + transcript + "' has no words");
  }
  if (!clip.video.empty()) clip.video_path = inputFile(folders, clip.video, "video");
  clip.character = fieldOf(fields, "character");
  if (!clip.character.empty()) clip.character_path = inputFile(folders, clip.character, "character");
}

ClipRequest clipRequest(int number, const Fields& fields, const InputFolders& folders, const ManifestOptions& options) {
  for (const auto& [column, value] : fields) common::requireUtf8(value, column);
  ClipRequest clip;
  clip.row = number;
  clip.id = rowId(number, fields);
  readSources(fields, folders, clip);
  clip.view = fieldOf(fields, "view").empty() ? options.view : fieldOf(fields, "view");
  clip.size = fieldOf(fields, "size").empty() ? options.size : fieldOf(fields, "size");
  clip.mouth_crop = fieldOf(fields, "mouth_crop").empty() ? options.mouth_crop : fieldOf(fields, "mouth_crop");
  clip.shading = fieldOf(fields, "shading").empty() ? options.shading : fieldOf(fields, "shading");
  clip.background = fieldOf(fields, "background").empty() ? options.background : fieldOf(fields, "background");
  checkRenderOptions(clip);
  clip.identity = seedIn("identity", fieldOf(fields, "identity"));
  clip.variation = seedIn("variation", fieldOf(fields, "variation"));
  const std::string fps = fieldOf(fields, "fps"), speed = fieldOf(fields, "speed");
  clip.fps = fps.empty() ? options.fps : numberIn("fps", fps, 0, 1000, true, "(0, 1000]");
  clip.speed = speed.empty() ? 1.0 : numberIn("speed", speed, 0.05, 20, false, "0.05..20");
  clip.silent = yesNo("silent", fieldOf(fields, "silent"));
  clip.caption = fieldOf(fields, "caption");
  image::requireTextLine(clip.caption, "caption");
  return clip;
}

}  // namespace

std::vector<ManifestRow> readManifest(const std::string& path, const ManifestOptions& options) {
  common::requireReadableFile(path, "manifest");
  std::string text = common::readTextFile(path, "manifest");
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  const std::vector<RawRow> raw = isJsonLines(path, text) ? jsonLinesRows(text) : csvRows(text, path);

  const InputFolders folders = inputFolders(path, options);
  std::vector<ManifestRow> rows;
  std::map<std::string, int> rowOfId;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    ManifestRow row;
    row.number = int(i) + 1;
    row.line = raw[i].line;
    row.error = raw[i].error;
    if (row.error.empty()) {
      try {
        row.clip = clipRequest(row.number, raw[i].fields, folders, options);
        auto [it, fresh] = rowOfId.emplace(row.clip->id, row.number);
        if (!fresh) {
          row.clip.reset();
          row.error = "id '" + it->first + "' is row " + std::to_string(it->second) + "'s too";
        }
      } catch (const std::runtime_error& e) {
        row.error = e.what();
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json requestJson(const ClipRequest& clip) {
  nlohmann::json request = {{"audio", clip.audio}, {"transcript", clip.transcript}, {"video", clip.video},
                            {"view", clip.view},   {"size", clip.size},             {"fps", clip.fps},
                            {"silent", clip.silent}, {"caption", clip.caption},     {"speed", clip.speed}};
  // Rows made before these columns, or without them, stay done: each only when it is set.
  if (!clip.mouth_crop.empty()) request["mouth_crop"] = clip.mouth_crop;
  if (clip.shading != "phong") request["shading"] = clip.shading;
  if (!clip.background.empty()) request["background"] = clip.background;
  if (clip.identity) request["identity"] = clip.identity;
  if (clip.variation) request["variation"] = clip.variation;
  if (!clip.character.empty()) request["character"] = clip.character;
  return request;
}

std::string rowLabel(const ManifestRow& row) {
  return "row " + std::to_string(row.number) + " (line " + std::to_string(row.line) + ")";
}

Shard parseShard(const std::string& text) {
  Shard shard;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> shard.index >> slash >> shard.count) || slash != '/' || (in >> extra) || shard.count < 1 ||
      shard.index < 0 || shard.index >= shard.count)
    throw std::runtime_error("--shard " + text + ": give I/N with 0 <= I < N, e.g. 0/16");
  return shard;
}

bool inShard(int row_number, const Shard& shard) { return (row_number - 1) % shard.count == shard.index; }

}  // namespace phonoscope::batch
