// phonoscope render: a clip of the face speaking from per-frame tension tracks, as H.264
// video with the dialogue sound (AAC) or as numbered PNG frames; the lip-reading options
// (view, silent, caption, slow motion) included.
#include "app/command.h"
#include "app/output.h"
#include "app/progress.h"
#include "face/face_model.h"
#include "render/render.h"

#include <cmath>
#include <filesystem>
#include <memory>

namespace phonoscope::app {
namespace {

struct RenderArgs {
  std::string tracks, audio, output;
  std::string view = "front", size = "640x480", shading = "phong", background, backend = "auto";
  double fps = 0;  // 0: the tracks' rate
  bool silent = false, slowSound = false;
  std::string caption;
  double speed = 1;
  int samples = 4, lipSamples = 8;
};

// Turns option text into render options; bad text is a usage error.
render::RenderOptions renderOptions(const RenderArgs& args) {
  render::RenderOptions o;
  try {
    o.view = render::parseView(args.view);
    glm::ivec2 size = render::parseSize(args.size);
    o.width = size.x, o.height = size.y;
    o.shading = render::parseShading(args.shading);
    if (!args.background.empty()) o.background = render::parseColour(args.background);
    o.samples = args.samples;
    render::validate(o);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  o.backend = args.backend == "egl" ? render::Backend::Egl
              : args.backend == "osmesa" ? render::Backend::OSMesa
                                         : render::Backend::Auto;
  return o;
}

render::ClipFormat outputFormat(const std::string& output) {
  render::ClipFormat format = render::clipFormatFor(output);
  std::string ext = std::filesystem::path(output).extension().string();
  if (format == render::ClipFormat::Video && ext != ".mp4" && ext != ".mov" && ext != ".mkv")
    throw UsageError("-o " + output + ": give a .mp4, .mov or .mkv file, or a folder ending in '/'");
  return format;
}

int run(const RenderArgs& args) {
  render::ClipOptions clip;
  clip.render = renderOptions(args);
  clip.format = outputFormat(args.output);
  if (args.fps < 0 || args.fps > 1000) throw UsageError("--fps must be in (0, 1000]");
  if (!(args.speed >= 0.05 && args.speed <= 20)) throw UsageError("--speed must be in 0.05..20");
  if (args.lipSamples < 2 || args.lipSamples > 64) throw UsageError("--lip-samples must be in 2..64");
  if (clip.format == render::ClipFormat::Video && (clip.render.width % 2 || clip.render.height % 2))
    throw UsageError("--size " + args.size + ": video needs an even width and height");

  requireReadableFile(args.tracks, "tracks file");
  if (!args.audio.empty()) requireReadableFile(args.audio, "audio file");
  AtomicOutput output(args.output, commonOptions().force);  // refuses an existing output now

  render::PoseFrames tracks = render::readPoseFrames(args.tracks);
  face::FaceModel model = face::defaultFace();
  for (std::size_t i = 0; i < tracks.frames.size(); ++i) {
    try {
      face::parameterVector(model.rig, tracks.frames[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error(args.tracks + ": frame " + std::to_string(i) + ": " + e.what());
    }
  }

  clip.fps = args.fps > 0 ? args.fps : tracks.fps;
  clip.frame_count = int(std::ceil(tracks.frames.size() / tracks.fps * clip.fps - 1e-6));
  clip.audio = args.audio;
  clip.silent = args.silent;
  clip.caption = args.caption;
  clip.speed = args.speed;
  clip.slowed_sound = args.slowSound;
  Progress progress("render");
  clip.progress = [&](double f) { progress.update(f); };

  face::PoseOptions poseOptions;
  poseOptions.lip_samples = args.lipSamples;
  face::Pose lastPose;
  face::TriangleMesh lastMesh;
  bool havePose = false;
  render::FrameSource source = [&](int frame) {
    face::Pose pose = render::poseAt(tracks, frame / clip.fps);
    if (!havePose || pose != lastPose) {  // held poses are posed once
      lastMesh = face::poseMesh(model, pose, poseOptions);
      lastPose = std::move(pose), havePose = true;
    }
    return lastMesh;
  };
  std::string target = output.temporary().string();
  render::writeClip(source, clip, target);
  output.commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  app.add_option("tracks", args->tracks,
                 "Per-frame tension tracks (JSON: {\"fps\":..,\"frames\":[{..}]} or the speech map's tracks)")
      ->required();
  app.add_option("-o,--output", args->output, "Video file (.mp4, .mov, .mkv) or folder ending in '/' for PNG frames")
      ->required();
  app.add_option("--audio", args->audio, "Sound track to mux (any file ffmpeg reads); sets the frame count");
  app.add_option("--view", args->view, "front, side, three-quarter, split or mouth")->capture_default_str();
  app.add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--fps", args->fps, "Frame rate (24, 25, 30 or any; default: the tracks' rate)");
  app.add_flag("--silent", args->silent, "Leave the sound out (the frame count still follows --audio)");
  app.add_option("--caption", args->caption, "Text burned in at the bottom of every frame");
  app.add_option("--speed", args->speed, "Playback speed; < 1 is slow motion (frames held longer)")
      ->capture_default_str();
  app.add_flag("--slow-sound", args->slowSound, "With --speed, keep the sound, stretched to match");
  app.add_option("--shading", args->shading, "phong or gouraud")->capture_default_str();
  app.add_option("--samples", args->samples, "Multisample anti-aliasing: 1, 2, 4 or 8")->capture_default_str();
  app.add_option("--background", args->background, "Background colour, #RRGGBB or R,G,B in 0..1");
  app.add_option("--lip-samples", args->lipSamples, "Lip patch tessellation (n x n per patch)")
      ->capture_default_str();
  app.add_option("--backend", args->backend, "auto (EGL, else OSMesa), egl or osmesa")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->capture_default_str();
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("render", "Render a clip of the face from tension tracks, with the sound", setup);

}  // namespace phonoscope::app
