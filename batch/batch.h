// Batches of clips (phonoscope batch): the manifest's rows checked into clip requests, the
// rows' outputs in the output folder (done, to do, or made from other options), one clip
// made from its row by the pipeline (pipeline/), and the batch itself: the rows to do made
// by worker processes (this program run again on one row each), resumably, in shards.
// Uses: common, recognition (transcript words), render (option checks), pipeline.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phonoscope::batch {

// ---- The manifest ------------------------------------------------------------------------

// What a row gets for a column it leaves empty, where its relative paths start, and where
// its inputs may be.
struct ManifestOptions {
  std::string view = "front";    // render view name
  std::string size = "640x480";  // WIDTHxHEIGHT, even numbers (H.264)
  double fps = 25;               // frames per second, (0, 1000]
  std::string mouth_crop;        // WIDTHxHEIGHT of a mouth-centred crop clip; empty: none
  std::string shading = "phong"; // phong or gouraud
  std::string background;        // #RRGGBB or R,G,B in 0..1; empty: the renderer's
  std::filesystem::path folder;  // relative paths start here; empty: the manifest's folder
  // Folders a row's files may be in besides that one (--allow-inputs-under).
  std::vector<std::filesystem::path> input_folders;
};

// One clip as its row asks for it: checked, with the defaults filled in.
struct ClipRequest {
  int row = 0;              // 1-based data row of the manifest (the header is not a row)
  std::string id;           // names the outputs OUT/<id>.mp4, OUT/<id>.json; default: the row, 0001
  std::string audio;        // as written in the manifest (relative to its folder, or options.folder)
  std::string transcript;   // the words said (read from the file when the column names a .txt file)
  std::string video;        // as written; empty for transcript rows
  std::string view, size;   // render view and WIDTHxHEIGHT
  double fps = 25;          // frames per second
  bool silent = false;      // clip without the sound
  std::string caption;      // burned-in text; empty: none
  double speed = 1;         // playback speed, < 1 slow motion
  std::string mouth_crop;   // WIDTHxHEIGHT of the mouth clip <id>.mouth.mp4; empty: none
  std::string shading = "phong", background;  // as the render options; background empty: the renderer's
  std::uint64_t identity = 0;   // face/identity.h seed; 0: the default face
  std::uint64_t variation = 0;  // render/variation.h seed; 0: none
  std::string character;    // as written: the character file (phonoscope rig); empty: the default face
  std::filesystem::path audio_path, video_path, character_path;  // absolute
};

struct ManifestRow {
  int number = 0;                   // 1-based data row
  int line = 0;                     // line of the manifest the row starts on
  std::optional<ClipRequest> clip;  // empty when the row is bad
  std::string error;                // why it is bad
};

// Columns (CSV header) or keys (JSON lines): id, audio, transcript, video, view, size, fps,
// silent, caption, speed, mouth_crop, shading, background, identity, variation (seeds: whole
// numbers 0..face::kMaxSeed). CSV: RFC 4180 (quoted fields, "" for a quote, CRLF or LF, a
// UTF-8 BOM); JSON lines: one object per line, values strings, numbers, booleans or null.
// Every field is UTF-8 text. The files a row names (audio, video, a transcript .txt file)
// must be, once links are resolved, inside the manifest's folder or one of
// options.input_folders.
// JSON lines when the name ends in .jsonl/.ndjson/.json or the text starts with '{'.
// Throws "path: problem" when the file cannot be read, the CSV header is bad (an unknown or
// repeated column, no audio column) or a quote is never closed; every other problem makes
// that row bad and leaves the rest alone. Ids must be unique (a repeat is a bad row).
std::vector<ManifestRow> readManifest(const std::string& path, const ManifestOptions& options);

// Row label for messages: "row 3 (line 4)".
std::string rowLabel(const ManifestRow& row);

// ---- Shards ------------------------------------------------------------------------------

// Slice I of N of a manifest: rows whose (number - 1) % N == I, the same on every machine.
struct Shard {
  int index = 0, count = 1;
};
Shard parseShard(const std::string& text);  // "I/N" with 0 <= I < N; throws std::runtime_error
bool inShard(int row_number, const Shard& shard);

// ---- Outputs -----------------------------------------------------------------------------

std::filesystem::path clipPath(const std::filesystem::path& folder, const std::string& id);      // <id>.mp4
std::filesystem::path metadataPath(const std::filesystem::path& folder, const std::string& id);  // <id>.json
std::filesystem::path mouthClipPath(const std::filesystem::path& folder, const std::string& id);  // <id>.mouth.mp4

// The fields of a request that make its clip (what the metadata keeps as "request").
nlohmann::json requestJson(const ClipRequest& clip);

// Done: the metadata (written last) holds this request and the clip is there. Conflict:
// the metadata holds another request or is not a batch's (kept unless --force). ToDo:
// nothing, or a half-finished row (a clip without metadata, temporaries).
enum class RowState { Done, ToDo, Conflict };
RowState rowState(const std::filesystem::path& folder, const ClipRequest& clip);

// Removes what a half-finished or redone row left: its clip, metadata and temporaries.
void clearRow(const std::filesystem::path& folder, const std::string& id);

// Makes one clip in `folder`: aligns the transcript (PocketSphinx), makes the phonetic
// tracks and renders them (a video row: trace, fit, sync and render), then writes the
// metadata: request, duration, words and phone timings, tension tracks, the identity and
// the variation with their drawn parameters, the per-frame mouth labels. The metadata is
// committed last, right after the clip, as the sign that the row is done; a failure before
// it is in place leaves neither at its final name. Throws "what: problem".
void makeClip(const ClipRequest& clip, const std::filesystem::path& folder);

// ---- The batch -------------------------------------------------------------------------

struct BatchRequest {
  std::string manifest;            // as given (rows name files relative to its folder)
  std::filesystem::path output;    // the output folder, made if missing
  ManifestOptions defaults;
  Shard shard;
  int jobs = 1;                    // worker processes at once
  bool force = false;              // redo rows that are done or made from other options
  std::function<void(double)> progress;
};

struct BatchTally {
  int selected = 0, done = 0, made = 0;    // rows in the shard, done before, made now
  std::map<int, std::string> failures;     // by row number: "row 3 (line 4): problem"
  int finished() const { return done + made + int(failures.size()); }
};

// Makes every row of the shard still to do, `jobs` workers at a time (each runs this
// program's `batch --row`).
BatchTally runBatch(const BatchRequest& request);

// The one row `row` (1-based) of the manifest, in this process (what a worker does).
// Throws "problem" for a bad row, a row out of range or a conflict without force.
void runRow(const BatchRequest& request, int row);

}  // namespace phonoscope::batch
