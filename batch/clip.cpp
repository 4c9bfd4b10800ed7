// One clip of a batch and its outputs: the clip made by the pipeline in this process, the
// metadata last.
#include "batch/batch.h"

#include "batch/detail/labels.h"

#include "common/atomic_output.h"
#include "common/text.h"
#include "pipeline/pipeline.h"

#include <cctype>
#include <cstdio>

namespace fs = std::filesystem;
namespace sm = phonoscope::speechmap;

namespace phonoscope::batch {
namespace {

// Whether `name` is one of a row's temporaries: ".<id>.tmp<digits>." then anything.
bool isTemporaryOf(const std::string& name, const std::string& id) {
  const std::string prefix = "." + id + ".tmp";
  if (name.rfind(prefix, 0) != 0) return false;
  std::size_t i = prefix.size();
  const std::size_t digits = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  return i > digits && i < name.size() && name[i] == '.';
}

// The render options of a row.
pipeline::RenderRequest renderRequest(const ClipRequest& clip) {
  pipeline::RenderRequest r;
  r.clip.render.view = render::parseView(clip.view);
  const glm::ivec2 size = render::parseSize(clip.size);
  r.clip.render.width = size.x, r.clip.render.height = size.y;
  r.clip.fps = clip.fps;
  r.clip.speed = clip.speed;
  r.clip.silent = clip.silent;
  r.clip.caption = clip.caption;
  r.clip.audio = clip.audio_path.string();
  r.clip.render.shading = render::parseShading(clip.shading);
  if (!clip.background.empty()) r.clip.render.background = render::parseColour(clip.background);
  r.identity = face::identityFromSeed(clip.identity);
  r.variation = render::variationFromSeed(clip.variation);
  if (!clip.character.empty())
    r.character = std::make_shared<const face::Character>(face::readCharacter(clip.character_path.string()));
  return r;
}

void addAlignment(const recognition::Alignment& alignment, double fps, nlohmann::json& meta) {
  const nlohmann::json labels = detail::timeLabels(alignment, fps);
  meta["words"] = labels["words"];
  meta["phones"] = labels["phones"];
}

// A transcript row: phonoscope sync's phonetic path with its defaults, then the render.
sm::FrameTracks phoneticClip(const ClipRequest& clip, const audio::Audio& sound, const fs::path& path,
                             nlohmann::json& meta) {
  const recognition::Alignment alignment = pipeline::alignTranscript(sound, clip.transcript);
  addAlignment(alignment, clip.fps, meta);
  pipeline::SyncOptions options;
  options.fps = clip.fps;
  const pipeline::Sync sync = pipeline::syncFromPhones(sound, alignment.phones, options, clip.audio);
  pipeline::RenderRequest render = renderRequest(clip);
  render.clip.frame_count = pipeline::soundFrames(sound, clip.fps);
  pipeline::renderTracks(sync.tracks, render, path.string());
  return sync.tracks;
}

// A video row: trace, fit, sync and render, as phonoscope run does.
sm::FrameTracks videoClip(const ClipRequest& clip, const audio::Audio& sound, const fs::path& path,
                          nlohmann::json& meta) {
  pipeline::RunRequest run;
  run.audio = clip.audio_path.string();
  run.video = clip.video_path.string();
  run.sync.fps = clip.fps;
  run.render = renderRequest(clip);
  const pipeline::RunResult result = pipeline::runPipeline(run, path.string());
  if (!clip.transcript.empty()) addAlignment(pipeline::alignTranscript(sound, clip.transcript), clip.fps, meta);
  return result.sync.tracks;
}

// The clip and its metadata, both written, committed together: the clip first, then the
// metadata (the sign that the row is done). A crash between the two leaves a clip without
// metadata, which rowState takes for a row to do; a metadata that fails to go into place
// takes the clip away with it.
void commitTogether(common::AtomicOutput& clip, common::AtomicOutput* mouth, common::AtomicOutput& metadata) {
  clip.commit();
  try {
    if (mouth) mouth->commit();
    metadata.commit();
  } catch (...) {
    std::error_code ignored;
    fs::remove(clip.target(), ignored);
    if (mouth) fs::remove(mouth->target(), ignored);
    throw;
  }
}

}  // namespace

fs::path clipPath(const fs::path& folder, const std::string& id) { return folder / (id + ".mp4"); }
fs::path metadataPath(const fs::path& folder, const std::string& id) { return folder / (id + ".json"); }
fs::path mouthClipPath(const fs::path& folder, const std::string& id) { return folder / (id + ".mouth.mp4"); }

RowState rowState(const fs::path& folder, const ClipRequest& clip) {
  const fs::path metadata = metadataPath(folder, clip.id);
  std::error_code error;
  if (!fs::exists(fs::symlink_status(metadata, error))) return RowState::ToDo;
  nlohmann::json stored;
  try {
    stored = nlohmann::json::parse(common::readTextFile(metadata.string(), "metadata"), nullptr, false);
  } catch (const std::runtime_error&) {  // not a file, too large, unreadable: not a batch's
    return RowState::Conflict;
  }
  if (!stored.is_object() || !stored.contains("request") || stored["request"] != requestJson(clip))
    return RowState::Conflict;
  return fs::is_regular_file(clipPath(folder, clip.id), error) ? RowState::Done : RowState::ToDo;
}

void clearRow(const fs::path& folder, const std::string& id) {
  // The metadata first: the row stays undone if this stops midway.
  std::vector<fs::path> doomed{metadataPath(folder, id), clipPath(folder, id), mouthClipPath(folder, id)};
  for (const auto& entry : fs::directory_iterator(folder))
    if (isTemporaryOf(entry.path().filename().string(), id)) doomed.push_back(entry.path());
  std::error_code error;
  for (const fs::path& path : {doomed[0], doomed[1]})
    if (fs::is_directory(fs::symlink_status(path, error)))
      throw std::runtime_error(path.string() + ": a folder, not the row's output (nothing removed)");
  for (const fs::path& path : doomed) {
    fs::remove_all(path, error);
    if (error) throw std::runtime_error(path.string() + ": cannot remove (" + error.message() + ")");
  }
}

void makeClip(const ClipRequest& clip, const fs::path& folder) {
  const audio::Audio sound = audio::readSoundTrack(clip.audio_path.string());
  nlohmann::json meta = {{"id", clip.id},
                         {"row", clip.row},
                         {"clip", clipPath(folder, clip.id).filename().string()},
                         {"request", requestJson(clip)},
                         {"duration_s", detail::microseconds(sound.duration_s())}};
  common::AtomicOutput video(clipPath(folder, clip.id), true);
  common::AtomicOutput out(metadataPath(folder, clip.id), true);
  const sm::FrameTracks tracks =
      clip.video.empty() ? phoneticClip(clip, sound, video.temporary(), meta) : videoClip(clip, sound, video.temporary(), meta);
  meta["tracks"] = nlohmann::json::parse(sm::formatFrameTracks(tracks));
  pipeline::RenderRequest render = renderRequest(clip);
  render.clip.frame_count = tracks.frame_count;
  meta["identity"] = face::identityJson(render.identity);
  meta["variation"] = render::variationJson(render.variation);
  meta["frames"] = detail::mouthLabels(tracks, render);
  meta["program"] = std::string("phonoscope ") + PHONOSCOPE_VERSION;
  std::optional<common::AtomicOutput> mouth;
  if (!clip.mouth_crop.empty()) {
    mouth.emplace(mouthClipPath(folder, clip.id), true);
    const glm::ivec2 crop_size = render::parseSize(clip.mouth_crop);
    const std::vector<detail::MouthWindow> windows = detail::mouthWindows(meta["frames"], render, crop_size);
    detail::writeMouthClip(video.temporary(), render.clip, windows, crop_size, mouth->temporary());
    meta["mouth_clip"] = mouthClipPath(folder, clip.id).filename().string();
    meta["mouth_crop"] = {{"width", windows.front().width}, {"height", windows.front().height}};
    for (std::size_t j = 0; j < windows.size(); ++j) meta["frames"][j]["mouth_crop"] = {windows[j].x, windows[j].y};
  }
  out.write(meta.dump() + "\n");
  commitTogether(video, mouth ? &*mouth : nullptr, out);
}

}  // namespace phonoscope::batch
