// Batches of clips (phonoscope batch): the manifest's rows checked into clip requests, the
// rows' outputs in the output folder (done, to do, or made from other options), one clip
// made from its row, and the worker processes (this program run again) that make them.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace phonoscope::app::batch {

// ---- The manifest ------------------------------------------------------------------------

// What a row gets for a column it leaves empty, and whether video rows can be made.
struct ManifestOptions {
  std::string view = "front";    // render view name
  std::string size = "640x480";  // WIDTHxHEIGHT, even numbers (H.264)
  double fps = 25;               // frames per second, (0, 1000]
  bool video_rows = false;       // this program has the run command (trace, fit, sync, render)
};

// One clip as its row asks for it: checked, with the defaults filled in.
struct ClipRequest {
  int row = 0;              // 1-based data row of the manifest (the header is not a row)
  std::string id;           // names the outputs OUT/<id>.mp4, OUT/<id>.json; default: the row, 0001
  std::string audio;        // as written in the manifest (relative to the manifest's folder)
  std::string transcript;   // the words said (read from the file when the column names one)
  std::string video;        // as written; empty for transcript rows
  std::string view, size;   // render view and WIDTHxHEIGHT
  double fps = 25;          // frames per second
  bool silent = false;      // clip without the sound
  std::string caption;      // burned-in text; empty: none
  double speed = 1;         // playback speed, < 1 slow motion
  std::filesystem::path audio_path, video_path;  // absolute
};

struct ManifestRow {
  int number = 0;                   // 1-based data row
  int line = 0;                     // line of the manifest the row starts on
  std::optional<ClipRequest> clip;  // empty when the row is bad
  std::string error;                // why it is bad
};

// Columns (CSV header) or keys (JSON lines): id, audio, transcript, video, view, size, fps,
// silent, caption, speed. CSV: RFC 4180 (quoted fields, "" for a quote, CRLF or LF, a
// UTF-8 BOM); JSON lines: one object per line, values strings, numbers, booleans or null.
// JSON lines when the name ends in .jsonl/.ndjson/.json or the text starts with '{'.
// Throws "path: problem" when the file cannot be read, the CSV header is bad (an unknown or
// repeated column, no audio column) or a quote is never closed; every other problem makes
// that row bad and leaves the rest alone. Ids must be unique (a repeat is a bad row).
std::vector<ManifestRow> readManifest(const std::string& path, const ManifestOptions& options);

// Whether this program has the run command, which video rows need.
bool runCommandAvailable();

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
// tracks and renders them (a video row runs the run command instead), then writes the
// metadata: request, duration, words and phone timings, tension tracks. The metadata is
// written last, as the sign that the row is done. Throws "what: problem".
void makeClip(const ClipRequest& clip, const std::filesystem::path& folder);

// ---- Worker processes --------------------------------------------------------------------

// This program (/proc/self/exe) run with `arguments` (argv[0] excluded), standard input
// closed, standard error kept in an anonymous file for the failure's message.
class SelfProcess {
 public:
  explicit SelfProcess(const std::vector<std::string>& arguments);  // throws when it cannot start
  ~SelfProcess();  // a process not yet reaped is killed and reaped
  SelfProcess(const SelfProcess&) = delete;
  SelfProcess& operator=(const SelfProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Takes the status waitpid() gave for it: empty when it succeeded, else its message.
  std::string reaped(int wait_status);
  std::string wait();  // waits for it, then as reaped()

 private:
  pid_t pid_ = -1;
  std::FILE* err_ = nullptr;
};

}  // namespace phonoscope::app::batch
