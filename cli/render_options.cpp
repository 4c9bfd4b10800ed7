#include "cli/render_options.h"

#include "cli/command.h"
#include "common/text.h"
#include "cli/input.h"
#include "image/image.h"

#include <filesystem>

namespace phonoscope::cli {

void addClipOptions(CLI::App& app, ClipArgs& args) {
  app.add_option("--view", args.view, "front, side, three-quarter, split or mouth")->capture_default_str();
  app.add_option("--size", args.size, "Image size WIDTHxHEIGHT")->capture_default_str();
  app.add_flag("--silent", args.silent, "Leave the sound out (the frame count still follows the sound)");
  app.add_option("--caption", args.caption, "Text burned in at the bottom of every frame");
  app.add_option("--speed", args.speed, "Playback speed; < 1 is slow motion (frames held longer)")
      ->capture_default_str();
  app.add_flag("--slow-sound", args.slow_sound, "With --speed, keep the sound, stretched to match");
  app.add_option("--shading", args.shading, "phong or gouraud")->capture_default_str();
  app.add_option("--samples", args.samples, "Multisample anti-aliasing: 1, 2, 4 or 8")->capture_default_str();
  app.add_option("--background", args.background, "Background colour, #RRGGBB or R,G,B in 0..1");
  app.add_option("--lip-samples", args.lip_samples, "Lip patch tessellation (n x n per patch)")->capture_default_str();
  app.add_option("--identity", args.identity, "Whose face: a seed 0..999999999999999999 (0: the default face)");
  app.add_option("--variation", args.variation,
                 "Light, camera, head motion and blinks drawn from a seed 0..999999999999999999 (0: none)");
  app.add_option("--character", args.character, "Character file of `phonoscope rig` (default: the built-in face)");
  app.add_option("--backend", args.backend, "auto (EGL, else OSMesa), egl or osmesa")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->capture_default_str();
}

namespace {

// Runs `parse`, a bad value being a usage error naming `option` (unless the message does).
template <class Parse>
auto optionValue(const std::string& option, Parse parse) {
  try {
    return parse();
  } catch (const std::runtime_error& e) {
    throw UsageError(option.empty() ? std::string(e.what()) : option + ": " + e.what());
  }
}

}  // namespace

std::uint64_t seedOption(const std::string& option, const std::string& text) {
  if (text.empty()) return 0;
  return optionValue("", [&] { return std::uint64_t(common::parseWhole(text, option, 0, face::kMaxSeed)); });
}

render::RenderOptions renderOptions(const ClipArgs& args) {
  render::RenderOptions o;
  o.view = optionValue("--view", [&] { return render::parseView(args.view); });
  const glm::ivec2 size = optionValue("", [&] { return render::parseSize(args.size, "--size"); });
  o.width = size.x, o.height = size.y;
  o.shading = optionValue("--shading", [&] { return render::parseShading(args.shading); });
  if (!args.background.empty())
    o.background = optionValue("--background", [&] { return render::parseColour(args.background); });
  if (args.samples != 1 && args.samples != 2 && args.samples != 4 && args.samples != 8)
    throw UsageError("--samples must be 1, 2, 4 or 8");
  o.samples = args.samples;
  optionValue("--view " + args.view, [&] { return render::validate(o), 0; });
  o.backend = args.backend == "egl" ? render::Backend::Egl
              : args.backend == "osmesa" ? render::Backend::OSMesa
                                         : render::Backend::Auto;
  return o;
}

pipeline::RenderRequest renderRequest(const ClipArgs& args, const std::string& output) {
  pipeline::RenderRequest r;
  r.clip.render = renderOptions(args);
  r.clip.format = render::clipFormatFor(output);
  const std::string ext = std::filesystem::path(output).extension().string();
  if (r.clip.format == render::ClipFormat::Video && ext != ".mp4" && ext != ".mov" && ext != ".mkv")
    throw UsageError("-o " + output + ": give a .mp4, .mov or .mkv file, or a folder ending in '/'");
  if (!(args.speed >= 0.05 && args.speed <= 20)) throw UsageError("--speed must be in 0.05..20");
  if (args.lip_samples < 2 || args.lip_samples > 64) throw UsageError("--lip-samples must be in 2..64");
  if (r.clip.format == render::ClipFormat::Video && (r.clip.render.width % 2 || r.clip.render.height % 2))
    throw UsageError("--size " + args.size + ": video needs an even width and height");
  try {
    image::requireTextLine(args.caption, "--caption");
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  r.clip.silent = args.silent;
  r.clip.caption = args.caption;
  r.clip.speed = args.speed;
  r.clip.slowed_sound = args.slow_sound;
  r.pose.lip_samples = args.lip_samples;
  r.identity = face::identityFromSeed(seedOption("--identity", args.identity));
  r.variation = render::variationFromSeed(seedOption("--variation", args.variation));
  if (!args.character.empty())
    r.character = std::make_shared<const face::Character>(face::readCharacter(inputPath(args.character)));
  return r;
}

}  // namespace phonoscope::cli
