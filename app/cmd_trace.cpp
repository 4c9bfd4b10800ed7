// phonoscope trace: traces mouth keys from video of the actor (fitting/trace.h) and
// writes a keys file (JSON, or CSV by the .csv extension), optionally a review sheet.
#include "app/command.h"
#include "app/output.h"
#include "app/progress.h"
#include "fitting/fitting.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <iostream>
#include <memory>
#include <optional>

namespace phonoscope::app {
namespace {

namespace fit = phonoscope::fitting;

struct TraceArgs {
  std::string video, output, review, review_keys;
  std::string landmark_model = fit::kDefaultLandmarkModel;
  bool all_frames = false, at_accents = false, no_stabilise = false;
  int every = 0;
};

std::string defaultOutput(const std::string& video) {
  return std::filesystem::path(video).stem().string() + ".keys.json";
}

bool isCsv(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".csv" || ext == ".CSV";
}

void writeFile(const AtomicOutput& out, const std::string& text) {
  std::ofstream f(out.temporary(), std::ios::binary);
  f << text;
  if (!f.flush()) throw std::runtime_error(out.target().string() + ": cannot write");
}

int runTrace(const TraceArgs& a) {
  const bool quiet = commonOptions().quiet, force = commonOptions().force;
  if (a.every < 0) throw UsageError("--every needs a positive frame count");
  requireReadableFile(a.video, "video");

  // Refuse existing outputs before the long job; nothing is written until all succeeded.
  std::unique_ptr<AtomicOutput> review;
  if (!a.review.empty()) review = std::make_unique<AtomicOutput>(a.review, force);
  if (!a.review_keys.empty()) {  // review an existing (perhaps edited) keys file
    if (!review) throw UsageError("--review-keys needs --review SHEET.png");
    fit::KeySet keys = fit::readKeysFile(a.review_keys);
    fit::writeReviewSheet(a.video, keys, review->temporary().string());
    review->commit();
    return 0;
  }
  std::string output = a.output.empty() ? defaultOutput(a.video) : a.output;
  std::unique_ptr<AtomicOutput> keys_out;
  if (output != "-") keys_out = std::make_unique<AtomicOutput>(output, force);

  // The sound's accents are found while the landmark model loads (a second or so).
  std::future<std::vector<int>> accents;
  if (!a.all_frames && a.every == 0)
    accents = std::async(std::launch::async,
                         [&a] { return fit::videoAccentFrames(a.video, fit::videoFrameRate(a.video)); });
  fit::LandmarkModel model(a.landmark_model);
  fit::TraceOptions options;
  options.stabilise = !a.no_stabilise;
  auto start = std::chrono::steady_clock::now();
  fit::Trace trace;
  {
    Progress progress("tracing");
    trace = fit::traceVideo(a.video, model, options, [&](double f) { progress.update(f); });
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<int> missing = fit::framesWithoutFace(trace);
  if (!missing.empty())
    std::cerr << a.video << ": no face on " << missing.size() << " frame" << (missing.size() > 1 ? "s" : "")
              << " (" << fit::frameRanges(missing) << "), skipped\n";

  std::vector<double> opening = fit::innerOpenings(trace);
  std::vector<int> frames;
  if (a.all_frames) frames = fit::allFaceFrames(trace);
  else if (a.every > 0) frames = fit::keysEvery(opening, a.every);
  else frames = fit::keysAtAccents(accents.get(), opening);
  fit::KeySet keys = fit::keysFromTrace(trace, frames);

  std::string text = isCsv(output) ? fit::keysCsvText(keys) : fit::keysJsonText(keys);
  if (review) fit::writeReviewSheet(a.video, keys, review->temporary().string());
  if (keys_out) writeFile(*keys_out, text);
  else std::cout << text;
  if (keys_out) keys_out->commit();
  if (review) review->commit();

  if (!quiet) {
    int fresh = 0;
    for (const fit::TracedFrame& f : trace.frames) fresh += f.detected;
    std::fprintf(stderr, "%s: traced %zu frames at %.0f fps (%d fresh detections), %zu keys (one per %.1f frames)%s%s\n",
                 a.video.c_str(), trace.frames.size(), trace.frames.size() / seconds, fresh, keys.keys.size(),
                 double(trace.frames.size()) / keys.keys.size(), keys_out ? " -> " : "",
                 keys_out ? output.c_str() : "");
  }
  return 0;
}

Runner setupTrace(CLI::App& cmd) {
  auto a = std::make_shared<TraceArgs>();
  cmd.add_option("video", a->video, "Video of the actor (any format OpenCV/ffmpeg reads)")->required();
  cmd.add_option("-o,--output", a->output,
                 "Keys file (.json, or .csv for the plain CSV; '-' for standard output) "
                 "[default: VIDEO's name .keys.json in the current folder]");
  auto* all = cmd.add_flag("--all-frames", a->all_frames, "A key on every frame with a face");
  auto* every = cmd.add_option("--every", a->every, "A key every N frames")->check(CLI::PositiveNumber);
  auto* accents = cmd.add_flag("--at-accents", a->at_accents,
                               "Keys at the sound track's accents and the mouth-opening extremes between "
                               "them (the default)");
  all->excludes(every)->excludes(accents);
  every->excludes(accents);
  cmd.add_option("--review", a->review, "Also write a contact sheet (PNG) of the key mouths with their points");
  cmd.add_option("--review-keys", a->review_keys,
                 "Do not trace: draw the --review sheet of this (edited) keys file on VIDEO");
  cmd.add_option("--landmark-model", a->landmark_model,
                 "dlib 68-point shape predictor model [default: Debian libdlib-data's]");
  cmd.add_flag("--no-stabilise", a->no_stabilise, "Keep the raw per-frame points (no temporal smoothing)");
  return [a] { return runTrace(*a); };
}

PHONOSCOPE_COMMAND("trace", "Trace mouth keys from video of the actor (dlib 68 points)", setupTrace);

}  // namespace
}  // namespace phonoscope::app
