// phonoscope run: the whole pipeline in one go (pipeline::runPipeline): from the sound
// track and the actor's video, trace the mouth at the accents, fit the keys to the
// muscles, sync, render; or from the sound track and a transcript: align, phonetic keys,
// render. Each stage's time and real-time factor is reported.
#include "cli/command.h"
#include "cli/input.h"
#include "cli/inputs.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "cli/render_options.h"
#include "common/text.h"
#include "pipeline/pipeline.h"

#include <cstdio>
#include <optional>

namespace phonoscope::cli {
namespace {

struct RunArgs {
  std::string audio, video, transcript, output, tracks_out;
  ClipArgs clip;
  double fps = 25;
};

// "run: 2.98 s of sound in 2.61 s (1.1x real time): trace 1.17 s (2.5x), ..." on stderr.
void reportTimes(const pipeline::RunResult& result) {
  double total = 0;
  for (const pipeline::StageTime& s : result.stages) total += s.seconds;
  std::fprintf(stderr, "run: %.2f s of sound in %.2f s (%.1fx real time):", result.sound_s, total,
               result.sound_s / total);
  for (std::size_t k = 0; k < result.stages.size(); ++k)
    std::fprintf(stderr, "%s %s %.2f s (%.1fx)", k ? "," : "", result.stages[k].name.c_str(),
                 result.stages[k].seconds, result.sound_s / result.stages[k].seconds);
  std::fprintf(stderr, "\n");
}

int run(RunArgs a) {
  if (a.video.empty() && a.transcript.empty()) throw UsageError("give --video or --transcript");
  if (!(a.fps > 0 && a.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  if (a.output == a.tracks_out) throw UsageError("-o and --tracks-out name the same file");
  Output output(a.output, "clip.mp4");
  std::optional<Output> tracks;
  if (!a.tracks_out.empty()) tracks.emplace(outputTarget(a.tracks_out, defaultStem(a.audio) + ".tracks.json"));
  pipeline::RunRequest request;
  request.render = renderRequest(a.clip, output.name());
  const bool ownSound = a.video == a.audio;  // `run clip.mpg --video clip.mpg`, or both '-'
  a.audio = inputPath(a.audio);
  if (ownSound) a.video = a.audio;
  else if (!a.video.empty()) a.video = inputPath(a.video);
  if (a.transcript == "-") a.transcript = inputPath(a.transcript);
  common::requireReadableFile(a.audio, "audio");
  if (!a.video.empty()) common::requireReadableFile(a.video, "video");
  if (!a.transcript.empty()) request.transcript = transcriptArgument(a.transcript);

  request.audio = a.audio;
  request.video = a.video;
  request.sync.fps = a.fps;
  request.sync.notes = [](const std::string& text) { note("run", text); };
  request.render.clip.fps = a.fps;
  request.render.clip.audio = a.audio;
  Progress tracing("tracing"), rendering("render");
  request.trace_progress = [&](double f) { tracing.update(f); };
  request.render_progress = [&](double f) { rendering.update(f); };
  const pipeline::RunResult result = pipeline::runPipeline(request, output.path());
  if (!commonOptions().quiet) reportTimes(result);
  output.commit();
  if (tracks) {
    tracks->write(speechmap::formatFrameTracks(result.sync.tracks));
    tracks->commit();
  }
  return 0;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.add_option("audio", a->audio, "The dialogue sound track (or the video, whose sound is used; '-': standard input)")
      ->required();
  auto* video = app.add_option("--video", a->video, "Video of the actor: traced, fitted (muscle-fitted sync)");
  auto* transcript = app.add_option("--transcript", a->transcript, "What is said, text or file (phonetic sync)");
  video->excludes(transcript);
  app.add_option("-o,--output", a->output,
                 "The clip (.mp4, .mov, .mkv, or a folder ending in / for PNGs; '-': MP4 to standard output)")
      ->required();
  app.add_option("--fps", a->fps, "Frame rate of the sync and the clip")->capture_default_str();
  addClipOptions(app, a->clip);
  app.add_option("--tracks-out", a->tracks_out, "Also keep the sync's tension tracks (JSON)");
  return [a]() { return run(*a); };
}

}  // namespace

PHONOSCOPE_COMMAND("run", "The whole pipeline: sound + video (trace, fit) or transcript (align) to a clip", setup);

}  // namespace phonoscope::cli
