// phonoscope run: the whole pipeline in one go. From the sound track and the actor's video:
// trace the mouth at the accents, fit the keys to the muscles, sync, render; or from the
// sound track and a transcript: align, phonetic keys, render. Each stage is its own
// subcommand (trace, sync, render), run here in order on files in a temporary folder.
#include "app/command.h"
#include "app/output.h"
#include "face/face_model.h"
#include "render/render.h"
#include "speechmap/speechmap.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace phonoscope::app {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string audio, video, transcript, output, tracks_out;
  std::string view = "front", size = "640x480", caption;
  double fps = 25, speed = 1;
  bool silent = false;
};

// A folder removed with the object.
struct WorkFolder {
  fs::path path = fs::temp_directory_path() / ("phonoscope-run-" + std::to_string(::getpid()));
  WorkFolder() { fs::create_directories(path); }
  ~WorkFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string operator/(const char* name) const { return (path / name).string(); }
};

struct StageTime {
  std::string name;
  double seconds = 0;
};

// Runs one stage and notes its wall time.
void stage(const char* name, const std::vector<std::string>& args, std::vector<StageTime>& times) {
  if (!commonOptions().quiet) std::cerr << "run: " << name << "...\n";
  auto start = std::chrono::steady_clock::now();
  if (runCommand(name, args) != 0) throw std::runtime_error(std::string("run: the ") + name + " stage failed");
  times.push_back({name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
}

// "run: 2.98 s of sound in 2.61 s (1.1x real time): trace 1.17 s (2.5x), ..." on stderr.
void reportTimes(const std::vector<StageTime>& times, const std::string& tracks) {
  const speechmap::FrameTracks t = speechmap::readFrameTracks(tracks);
  const double sound_s = t.frame_count / t.fps;
  double total = 0;
  for (const StageTime& s : times) total += s.seconds;
  std::fprintf(stderr, "run: %.2f s of sound in %.2f s (%.1fx real time):", sound_s, total, sound_s / total);
  for (size_t k = 0; k < times.size(); ++k)
    std::fprintf(stderr, "%s %s %.2f s (%.1fx)", k ? "," : "", times[k].name.c_str(), times[k].seconds,
                 sound_s / times[k].seconds);
  std::fprintf(stderr, "\n");
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.add_option("audio", a->audio, "The dialogue sound track (or the video, whose sound is used)")->required();
  auto* video = app.add_option("--video", a->video, "Video of the actor: traced, fitted (muscle-fitted sync)");
  auto* transcript = app.add_option("--transcript", a->transcript, "What is said, text or file (phonetic sync)");
  video->excludes(transcript);
  app.add_option("-o,--output", a->output, "The clip (.mp4, .mov, .mkv, or a folder ending in / for PNGs)")->required();
  app.add_option("--view", a->view, "front, side, three-quarter, split or mouth")->capture_default_str();
  app.add_option("--size", a->size, "Image size WxH")->capture_default_str();
  app.add_option("--fps", a->fps, "Frame rate of the sync and the clip")->capture_default_str();
  app.add_flag("--silent", a->silent, "Leave the sound out");
  app.add_option("--caption", a->caption, "Text burned in at the bottom");
  app.add_option("--speed", a->speed, "Playback speed; < 1 is slow motion")->capture_default_str();
  app.add_option("--tracks-out", a->tracks_out, "Also keep the sync's tension tracks (JSON)");
  return [a]() {
    if (a->video.empty() && a->transcript.empty()) throw UsageError("give --video or --transcript");
    requireReadableFile(a->audio, "audio");
    if (!a->video.empty()) requireReadableFile(a->video, "video");
    if (fs::exists(a->output) && !commonOptions().force)
      throw std::runtime_error(a->output + ": output exists (use --force to overwrite)");
    std::optional<AtomicOutput> keptTracks;
    if (!a->tracks_out.empty()) keptTracks.emplace(a->tracks_out, commonOptions().force);
    WorkFolder work;
    // The other core meanwhile builds the face and brings up GL (driver loaded, shaders
    // compiled once), which the render stage then finds ready.
    std::future<void> warm = std::async(std::launch::async, [] {
      render::RenderOptions one;
      one.threads = 1, one.width = one.height = 64;
      render::Renderer(one).render(face::poseMesh(face::defaultFace(), {}));
    });
    const std::string fps = std::to_string(a->fps), tracks = work / "tracks.json";
    std::vector<StageTime> times;
    if (!a->video.empty()) {
      stage("trace", {a->video, "--at-accents", "-o", work / "keys.json"}, times);
      stage("sync", {a->audio, "--keys", work / "keys.json", "--fps", fps, "-o", tracks}, times);
    } else {
      stage("sync", {a->audio, "--transcript", a->transcript, "--fps", fps, "-o", tracks}, times);
    }
    std::vector<std::string> render = {tracks, "--audio", a->audio, "--view", a->view, "--size", a->size,
                                       "--fps", fps, "--speed", std::to_string(a->speed), "-o", a->output};
    if (a->silent) render.push_back("--silent");
    if (!a->caption.empty()) render.insert(render.end(), {"--caption", a->caption});
    stage("render", render, times);
    if (!commonOptions().quiet) reportTimes(times, tracks);
    if (keptTracks) {
      fs::copy_file(tracks, keptTracks->temporary());
      keptTracks->commit();
    }
    return 0;
  };
}

}  // namespace

PHONOSCOPE_COMMAND("run", "The whole pipeline: sound + video (trace, fit) or transcript (align) to a clip", setup);

}  // namespace phonoscope::app
