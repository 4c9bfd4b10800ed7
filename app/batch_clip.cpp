// One clip of a batch and its outputs: the phonetic sync done here, the render (or, for a
// video row, the whole pipeline) as a child process of this program, the metadata last.
#include "app/batch.h"
#include "app/command.h"
#include "app/output.h"
#include "audio/audio.h"
#include "speechmap/speechmap.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
namespace sm = phonoscope::speechmap;

namespace phonoscope::app::batch {
namespace {

// The run command's options, read from the command itself (empty when there is none).
const CLI::App* runCommand() {
  static const std::unique_ptr<CLI::App> app = []() -> std::unique_ptr<CLI::App> {
    for (const Command& c : commands())
      if (c.name == "run") {
        auto probe = std::make_unique<CLI::App>();
        c.setup(*probe);
        return probe;
      }
    return nullptr;
  }();
  return app.get();
}

bool runHas(const std::string& option) { return runCommand()->get_option_no_throw(option) != nullptr; }

// Whether `name` is one of a row's temporaries: ".<id>.tmp<digits>." then anything.
bool isTemporaryOf(const std::string& name, const std::string& id) {
  const std::string prefix = "." + id + ".tmp";
  if (name.rfind(prefix, 0) != 0) return false;
  std::size_t i = prefix.size();
  const std::size_t digits = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  return i > digits && i < name.size() && name[i] == '.';
}

// A file of this process removed when it goes out of scope.
struct ScratchFile {
  fs::path path;
  ~ScratchFile() {
    std::error_code ignored;
    fs::remove(path, ignored);
  }
};

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

// The render options of a row, as options of the render (and run) command.
std::vector<std::string> clipOptions(const ClipRequest& clip) {
  std::vector<std::string> a{"--view=" + clip.view, "--size=" + clip.size, "--fps=" + number(clip.fps),
                             "--speed=" + number(clip.speed)};
  if (clip.silent) a.push_back("--silent");
  if (!clip.caption.empty()) a.push_back("--caption=" + clip.caption);
  return a;
}

// The row was cleared before; --force lets the stage replace a clip that a worker of a
// killed batch, still running, may have renamed into place meanwhile.
void runStage(const std::string& stage, const std::vector<std::string>& arguments) {
  std::vector<std::string> a{"--quiet", "--force", stage};
  a.insert(a.end(), arguments.begin(), arguments.end());
  const std::string failure = SelfProcess(a).wait();
  if (!failure.empty()) throw std::runtime_error(stage + ": " + failure);
}

// Aligns the transcript: the metadata's words and phones; the phones for the tracks.
std::vector<sm::PhoneInterval> align(const ClipRequest& clip, const audio::Audio& sound, nlohmann::json& meta) {
  const audio::Audio speech = sound.rate_hz == 16000 ? sound : audio::resample(sound, 16000);
  sm::Aligner aligner;
  const sm::Alignment alignment = aligner.align(speech.samples, speech.rate_hz, clip.transcript);
  meta["words"] = nlohmann::json::array();
  for (const sm::WordInterval& w : alignment.words)
    meta["words"].push_back({{"word", w.word}, {"start_s", w.start_s}, {"end_s", w.end_s}, {"guessed", w.guessed}});
  meta["phones"] = nlohmann::json::array();
  for (const sm::PhoneInterval& p : alignment.phones)
    meta["phones"].push_back({{"phone", p.phone}, {"start_s", p.start_s}, {"end_s", p.end_s}, {"word", p.word}});
  return alignment.phones;
}

}  // namespace

bool runCommandAvailable() { return runCommand() != nullptr; }

fs::path clipPath(const fs::path& folder, const std::string& id) { return folder / (id + ".mp4"); }
fs::path metadataPath(const fs::path& folder, const std::string& id) { return folder / (id + ".json"); }

RowState rowState(const fs::path& folder, const ClipRequest& clip) {
  const fs::path metadata = metadataPath(folder, clip.id);
  std::error_code error;
  if (!fs::exists(metadata, error)) return RowState::ToDo;
  const nlohmann::json stored = nlohmann::json::parse(readFile(metadata), nullptr, false);
  if (!stored.is_object() || !stored.contains("request") || stored["request"] != requestJson(clip))
    return RowState::Conflict;
  return fs::exists(clipPath(folder, clip.id), error) ? RowState::Done : RowState::ToDo;
}

void clearRow(const fs::path& folder, const std::string& id) {
  fs::remove(metadataPath(folder, id));  // first: the row stays undone if this stops midway
  fs::remove(clipPath(folder, id));
  for (const auto& entry : fs::directory_iterator(folder))
    if (isTemporaryOf(entry.path().filename().string(), id)) fs::remove_all(entry.path());
}

void makeClip(const ClipRequest& clip, const fs::path& folder) {
  const audio::Audio sound = audio::readSoundTrack(clip.audio_path.string());
  nlohmann::json meta = {{"id", clip.id},
                         {"row", clip.row},
                         {"clip", clipPath(folder, clip.id).filename().string()},
                         {"request", requestJson(clip)},
                         {"duration_s", sound.duration_s()}};
  std::vector<sm::PhoneInterval> phones;
  if (!clip.transcript.empty()) phones = align(clip, sound, meta);

  const ScratchFile tracks{folder / ("." + clip.id + ".tmp" + std::to_string(::getpid()) + ".tracks.json")};
  const std::string output = "--output=" + clipPath(folder, clip.id).string();
  if (clip.video.empty()) {
    // phonoscope sync's phonetic path with its defaults, then phonoscope render.
    const int frames = audio::frameCount(sound.duration_s(), clip.fps);
    const sm::TrackSet keys = sm::phoneticTracks(phones, sm::defaultVisemeTable(), clip.fps, frames);
    sm::FrameTracks sampled = sm::sampleTracks(keys, clip.fps, frames, "phonetic");
    sampled.visemes = sm::frameVisemes(phones, sm::defaultVisemeTable(), clip.fps, frames);
    writeFile(tracks.path, sm::formatFrameTracks(sampled));
    std::vector<std::string> a{tracks.path.string(), "--audio=" + clip.audio_path.string(), output};
    for (const std::string& o : clipOptions(clip)) a.push_back(o);
    runStage("render", a);
  } else {
    std::vector<std::string> a{clip.audio_path.string(), "--video=" + clip.video_path.string(), output};
    for (const std::string& o : clipOptions(clip))
      if (runHas(o.substr(0, o.find('=')))) a.push_back(o);
    if (runHas("--tracks-out")) a.push_back("--tracks-out=" + tracks.path.string());
    runStage("run", a);
  }
  if (fs::exists(tracks.path)) meta["tracks"] = nlohmann::json::parse(readFile(tracks.path));

  AtomicOutput out(metadataPath(folder, clip.id), true);
  writeFile(out.temporary(), meta.dump() + "\n");
  out.commit();
}

}  // namespace phonoscope::app::batch
