// phonoscope trace: traces mouth keys from video of the actor (pipeline::traceKeys) and
// writes a keys file (JSON, or CSV by the .csv extension), optionally a review sheet.
#include "cli/command.h"
#include "cli/input.h"
#include "cli/inputs.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "common/frames.h"
#include "common/text.h"
#include "pipeline/pipeline.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace phonoscope::cli {
namespace {


struct TraceArgs {
  std::string video, output, review, review_keys;
  std::string landmark_model = trace::kDefaultLandmarkModel;
  bool all_frames = false, at_accents = false, no_stabilise = false;
  std::optional<int> every;
};

std::string defaultOutput(const std::string& video) { return defaultStem(video) + ".keys.json"; }

bool isCsv(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".csv" || ext == ".CSV";
}

void report(const std::string& video, const pipeline::TracedKeys& traced, const std::string& output, bool toFile) {
  int fresh = 0;
  for (const trace::TracedFrame& f : traced.trace.frames) fresh += f.detected;
  const std::size_t frames = traced.trace.frames.size(), keys = traced.keys.keys.size();
  std::fprintf(stderr, "%s: traced %zu frames at %.0f fps (%d fresh detections), %zu keys (one per %.1f frames)%s%s\n",
               video.c_str(), frames, frames / traced.trace_seconds, fresh, keys, double(frames) / keys,
               toFile ? " -> " : "", toFile ? output.c_str() : "");
}

int runTrace(TraceArgs a) {
  if (a.every && (*a.every < 1 || *a.every > common::kMaxFrames))
    throw UsageError("--every " + std::to_string(*a.every) + ": give a whole number of frames in 1..1000000");
  const std::string output = outputTarget(a.output, defaultOutput(a.video));
  if (!a.review.empty() && a.review == output) throw UsageError("--review and -o name the same file");
  const std::string video = a.video == "-" ? "standard input" : a.video;
  a.video = inputPath(a.video);
  if (!a.review_keys.empty()) a.review_keys = inputPath(a.review_keys);
  common::requireReadableFile(a.video, "video");
  requireUtf8Argument(a.video, "the name of the video");  // the keys name their source
  // Refuse existing outputs before the long job; nothing is written until all succeeded.
  std::optional<Output> review;
  if (!a.review.empty()) review.emplace(a.review, "review.png");
  if (!a.review_keys.empty()) {  // review an existing (perhaps edited) keys file
    if (!review) throw UsageError("--review-keys needs --review SHEET.png");
    trace::writeReviewSheet(a.video, keys::readKeysFile(a.review_keys), review->path());
    review->commit();
    return 0;
  }
  Output keysOut(output);

  pipeline::TraceRequest request;
  request.video = a.video;
  request.landmark_model = a.landmark_model;
  request.choice = a.all_frames ? pipeline::KeyChoice::AllFrames
                   : a.every ? pipeline::KeyChoice::Every
                                 : pipeline::KeyChoice::AtAccents;
  request.every = a.every.value_or(0);
  request.options.stabilise = !a.no_stabilise;
  pipeline::TracedKeys traced;
  {
    Progress progress("tracing");
    request.progress = [&](double f) { progress.update(f); };
    traced = pipeline::traceKeys(request);
  }
  if (!traced.faceless.empty())
    std::cerr << video << ": no face on " << traced.faceless.size() << " frame"
              << (traced.faceless.size() > 1 ? "s" : "") << " (" << trace::frameRanges(traced.faceless)
              << "), skipped\n";
  keysOut.write(isCsv(output) ? keys::keysCsvText(traced.keys) : keys::keysJsonText(traced.keys));
  if (review) trace::writeReviewSheet(a.video, traced.keys, review->path());
  keysOut.commit();
  if (review) review->commit();
  if (!commonOptions().quiet) report(video, traced, output, !keysOut.toStandardOutput());
  return 0;
}

Runner setupTrace(CLI::App& cmd) {
  auto a = std::make_shared<TraceArgs>();
  cmd.add_option("video", a->video, "Video of the actor (any format ffmpeg reads; '-': standard input)")->required();
  cmd.add_option("-o,--output", a->output,
                 "Keys file (.json, or .csv for the plain CSV; '-' for standard output) "
                 "[default: VIDEO's name .keys.json in the current folder, or in DIR/]");
  auto* all = cmd.add_flag("--all-frames", a->all_frames, "A key on every frame with a face");
  auto* every = cmd.add_option("--every", a->every, "A key every N frames (1..1000000)");
  auto* accents = cmd.add_flag("--at-accents", a->at_accents,
                               "Keys at the sound track's accents and the mouth-opening extremes between "
                               "them (the default)");
  all->excludes(every)->excludes(accents);
  every->excludes(accents);
  cmd.add_option("--review", a->review,
                 "Also write a contact sheet (PNG) of the key mouths with their points ('-': standard output)");
  cmd.add_option("--review-keys", a->review_keys,
                 "Do not trace: draw the --review sheet of this (edited) keys file on VIDEO");
  cmd.add_option("--landmark-model", a->landmark_model,
                 "dlib 68-point shape predictor model [default: Debian libdlib-data's]");
  cmd.add_flag("--no-stabilise,--no-stabilize", a->no_stabilise, "Keep the raw per-frame points (no temporal smoothing)");
  return [a] { return runTrace(*a); };
}

PHONOSCOPE_COMMAND("trace", "Trace mouth keys from video of the actor (dlib 68 points)", setupTrace);

}  // namespace
}  // namespace phonoscope::cli
