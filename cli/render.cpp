// phonoscope render: a clip of the face speaking from per-frame tension tracks, as H.264
// video with the dialogue sound (AAC) or as numbered PNG frames; the lip-reading options
// (view, silent, caption, slow motion) included (pipeline::renderTracks).
#include "cli/command.h"
#include "cli/input.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "cli/render_options.h"
#include "common/frames.h"
#include "common/text.h"
#include "face/face_model.h"
#include "pipeline/pipeline.h"

#include <optional>

namespace phonoscope::cli {
namespace {

struct RenderArgs {
  std::string tracks, audio, output;
  ClipArgs clip;
  std::optional<double> fps;  // none: the tracks' rate
};

int run(RenderArgs args) {
  Output output(args.output, "clip.mp4");
  pipeline::RenderRequest request = renderRequest(args.clip, output.name());
  if (args.fps && !(*args.fps > 0 && *args.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  args.tracks = inputPath(args.tracks);
  if (!args.audio.empty()) args.audio = inputPath(args.audio);
  common::requireReadableFile(args.tracks, "tracks file");
  if (!args.audio.empty()) common::requireReadableFile(args.audio, "audio file");

  const speechmap::FrameTracks tracks = speechmap::readFrameTracks(args.tracks);
  if (tracks.frame_count == 0) throw std::runtime_error(args.tracks + ": no frames");
  pipeline::requireRigParameters(tracks, request.character ? request.character->rig : face::defaultRig(), args.tracks);
  request.clip.fps = args.fps.value_or(tracks.fps);
  request.clip.audio = args.audio;
  try {  // without sound, the clip is as long as the tracks: checked against the limit now
    if (args.audio.empty()) request.clip.frame_count = common::frameCount(tracks.duration_s(), request.clip.fps);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(args.tracks + ": " + e.what());
  }
  Progress progress("render");
  request.clip.progress = [&](double f) { progress.update(f); };
  pipeline::renderTracks(tracks, request, output.path());
  output.commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  app.add_option("tracks", args->tracks,
                 "Per-frame tension tracks (JSON: {\"fps\":..,\"frames\":[{..}]} or the speech map's tracks; "
                 "'-': standard input)")
      ->required();
  app.add_option("-o,--output", args->output,
                 "Video file (.mp4, .mov, .mkv; '-': MP4 to standard output) or folder ending in '/' for PNG frames")
      ->required();
  app.add_option("--audio", args->audio, "Sound track to mux (any file ffmpeg reads); sets the frame count");
  app.add_option("--fps", args->fps, "Frame rate (24, 25, 30 or any; default: the tracks' rate)");
  addClipOptions(app, args->clip);
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("render", "Render a clip of the face from tension tracks, with the sound", setup);

}  // namespace phonoscope::cli
