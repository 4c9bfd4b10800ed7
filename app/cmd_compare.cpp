// phonoscope compare: scores syncs against the actor's traced mouth (SPEC 7). Each tracks
// file is measured through the face model (width and opening per frame) and compared with
// the reference keys carried into model space: errors, correlation, lag, closures and
// over-articulation, as a table, a JSON report and a plot of the openings.
#include "app/command.h"
#include "app/output.h"
#include "app/progress.h"
#include "app/side_by_side.h"
#include "audio/audio.h"
#include "fitting/model_space.h"
#include "speechmap/align.h"
#include "speechmap/compare.h"
#include "speechmap/speechmap.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <optional>
#include <set>

namespace phonoscope::app {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string reference, phonemes, transcript, audio, report, plot, video, source, view = "front";
  std::vector<std::string> tracks, names;
};

// The traced mouth on every frame, in model millimetres.
speechmap::MouthSeries referenceSeries(const std::string& path, const face::MouthModel& model) {
  fitting::KeySet keys = fitting::readKeysFile(path);
  fitting::ModelSpace space = fitting::toModelSpace(keys, model, {}, path);
  speechmap::MouthSeries s;
  s.fps = keys.fps;
  int last = keys.keys.empty() ? -1 : keys.keys.back().frame;
  s.width_mm.assign(last + 1, std::nan(""));
  s.opening_mm.assign(last + 1, std::nan(""));
  for (const fitting::ModelKey& k : space.keys) {
    auto at = [&](const char* name) -> const Eigen::Vector2d* {
      auto it = k.points.find(name);
      return it == k.points.end() ? nullptr : &it->second;
    };
    const Eigen::Vector2d *cl = at("outer_6"), *cr = at("outer_0"), *up = at("inner_2"), *lo = at("inner_6");
    if (cl && cr) s.width_mm[k.frame] = (*cl - *cr).norm();
    else if (k.width_mm) s.width_mm[k.frame] = *k.width_mm;
    if (up && lo) s.opening_mm[k.frame] = std::max(0.0, up->y() - lo->y());
    else if (k.height_mm) s.opening_mm[k.frame] = *k.height_mm;
  }
  // Frames without a key (no face found) hold the previous key's values.
  for (size_t i = 1; i < s.width_mm.size(); ++i) {
    if (std::isnan(s.width_mm[i])) s.width_mm[i] = s.width_mm[i - 1];
    if (std::isnan(s.opening_mm[i])) s.opening_mm[i] = s.opening_mm[i - 1];
  }
  for (double v : s.width_mm)
    if (std::isnan(v)) throw std::runtime_error(path + ": the first frame has no mouth key");
  return s;
}

bool isBilabial(const std::string& phone) { return phone == "M" || phone == "B" || phone == "P"; }

std::vector<int> bilabialFrames(const std::vector<speechmap::PhoneInterval>& phones, double fps) {
  std::vector<int> frames;
  for (const auto& p : phones)
    if (isBilabial(p.phone)) frames.push_back(static_cast<int>(std::floor(0.5 * (p.start_s + p.end_s) * fps)));
  return frames;
}

void drawPlot(const std::string& path, const speechmap::MouthSeries& reference,
              const std::vector<speechmap::MouthSeries>& candidates, const std::vector<std::string>& names,
              const std::vector<int>& accents) {
  const int width = 1000, height = 360, left = 50, right = 20, top = 30, bottom = 40;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  size_t frames = reference.opening_mm.size();
  double top_mm = 1;
  for (double v : reference.opening_mm) top_mm = std::max(top_mm, v);
  for (const auto& c : candidates) for (double v : c.opening_mm) top_mm = std::max(top_mm, v);
  top_mm = std::ceil(top_mm / 5) * 5;
  auto x = [&](double f) { return left + int(f / std::max<size_t>(1, frames - 1) * (width - left - right)); };
  auto y = [&](double mm) { return height - bottom - int(mm / top_mm * (height - top - bottom)); };
  for (double mm = 0; mm <= top_mm; mm += 5) {
    cv::line(image, {left, y(mm)}, {width - right, y(mm)}, cv::Scalar(225, 225, 225));
    cv::putText(image, std::to_string(int(mm)), {8, y(mm) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(80, 80, 80));
  }
  for (int a : accents) cv::line(image, {x(a), top}, {x(a), height - bottom}, cv::Scalar(170, 210, 250), 1);
  const cv::Scalar colours[] = {{200, 90, 30}, {40, 40, 200}, {40, 150, 40}, {150, 40, 150}};
  auto curve = [&](const std::vector<double>& v, const cv::Scalar& colour, int thickness) {
    for (size_t i = 1; i < std::min(v.size(), frames); ++i)
      cv::line(image, {x(i - 1), y(v[i - 1])}, {x(i), y(v[i])}, colour, thickness, cv::LINE_AA);
  };
  curve(reference.opening_mm, cv::Scalar(0, 0, 0), 2);
  cv::putText(image, "reference (traced)", {left + 10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  for (size_t k = 0; k < candidates.size(); ++k) {
    curve(candidates[k].opening_mm, colours[k % 4], 1);
    cv::putText(image, names[k], {left + 180 + int(k) * 160, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colours[k % 4]);
  }
  cv::putText(image, "mouth opening (mm) per frame; accents in orange", {left, height - 12},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(80, 80, 80));
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the plot");
}

// The actor's mouth in the source frame, for the mouth view: a box 1.8 mouth widths wide
// (as the mouth view frames the model's) at 5:4, about the median mouth centre of the
// traced keys (pixel keys only; none otherwise).
std::optional<cv::Rect2d> mouthCrop(const std::string& reference) {
  const fitting::KeySet keys = fitting::readKeysFile(reference);
  if (keys.units != "px") return std::nullopt;
  std::vector<double> xs, ys, widths;
  for (const fitting::MouthKey& k : keys.keys) {
    auto l = k.points.find("outer_6"), r = k.points.find("outer_0");
    if (l == k.points.end() || r == k.points.end()) continue;
    xs.push_back(0.5 * (l->second.x() + r->second.x()));
    ys.push_back(0.5 * (l->second.y() + r->second.y()));
    widths.push_back((l->second - r->second).norm());
  }
  if (widths.empty()) return std::nullopt;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double w = 1.8 * median(widths), h = w / 1.25;
  return cv::Rect2d(median(xs) - w / 2, median(ys) - h / 2, w, h);
}

// How the first sync does against another: gains and error drops (positive: the first is better).
nlohmann::json difference(const std::string& a, const speechmap::SyncScore& sa, const std::string& b,
                          const speechmap::SyncScore& sb) {
  return {{"sync", a}, {"against", b}, {"opening_r_gain", sa.opening_r - sb.opening_r},
          {"opening_error_drop_pct", sb.opening_error_pct - sa.opening_error_pct},
          {"width_error_drop_pct", sb.width_error_pct - sa.width_error_pct},
          {"closure_hit_gain", sa.closures ? nlohmann::json(sa.closure_hit_rate - sb.closure_hit_rate) : nlohmann::json()}};
}

std::string differenceLine(const std::string& a, const speechmap::SyncScore& sa, const std::string& b,
                           const speechmap::SyncScore& sb) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%s vs %s: opening r %+.3f, opening error %+.2f and width error %+.2f points of rest width",
                a.c_str(), b.c_str(), sa.opening_r - sb.opening_r, sa.opening_error_pct - sb.opening_error_pct,
                sa.width_error_pct - sb.width_error_pct);
  return line;
}

nlohmann::json seriesJson(const speechmap::MouthSeries& s) {
  return {{"width_mm", s.width_mm}, {"opening_mm", s.opening_mm}};
}

// The phones for the closure hits: the timing file's, or the transcript aligned to the sound.
std::vector<speechmap::PhoneInterval> phonesOf(const CompareArgs& a, const std::optional<audio::Audio>& sound) {
  if (!a.phonemes.empty()) return speechmap::readPhoneFile(a.phonemes);
  if (a.transcript.empty()) return {};
  speechmap::Aligner aligner;
  return aligner.align(audio::resample(*sound, 16000).samples, 16000, textOrFile(a.transcript)).phones;
}

// Every tracks file measured through the model and scored; a table row each on stdout.
struct Scored {
  std::vector<speechmap::FrameTracks> syncs;
  std::vector<speechmap::MouthSeries> candidates;
  std::vector<speechmap::SyncScore> scores;
  std::vector<std::string> names;
  nlohmann::json report = nlohmann::json::array();
};

// How the report names a file: relative to the report's own folder, so that the two can
// move together (as given when the report goes to standard output).
std::string reportName(const CompareArgs& a, const std::string& file) {
  if (a.report.empty() || a.report == "-") return file;
  const fs::path folder = fs::absolute(a.report).parent_path();
  return fs::absolute(file).lexically_proximate(folder).string();
}

Scored scoreSyncs(const CompareArgs& a, const face::MouthModel& model, const speechmap::MouthSeries& reference,
                  const std::vector<int>& bilabials) {
  speechmap::CompareOptions options;
  options.rest_width_mm = model.restWidth();
  Scored out;
  std::printf("%-12s %8s %8s %7s %6s %5s %7s\n", "sync", "width%", "open%", "r", "closed", "lag", "overart");
  for (size_t k = 0; k < a.tracks.size(); ++k) {
    const speechmap::FrameTracks& tracks = out.syncs.emplace_back(speechmap::readFrameTracks(a.tracks[k]));
    if (std::abs(tracks.fps - reference.fps) > 1e-9)
      throw std::runtime_error(a.tracks[k] + ": " + std::to_string(tracks.fps) + " fps, the reference has " +
                               std::to_string(reference.fps));
    const std::string& name = out.names.emplace_back(
        a.names.empty() ? (tracks.method.empty() ? a.tracks[k] : tracks.method) : a.names[k]);
    const speechmap::MouthSeries& series = out.candidates.emplace_back(speechmap::measureTracks(tracks, model));
    const speechmap::SyncScore& s = out.scores.emplace_back(speechmap::compareSync(series, reference, bilabials, options));
    const nlohmann::json closureRate = s.closures ? nlohmann::json(s.closure_hit_rate) : nlohmann::json();
    std::printf("%-12s %8.2f %8.2f %7.3f %6s %5d %7.2f\n", name.c_str(), s.width_error_pct, s.opening_error_pct,
                s.opening_r, s.closures ? std::to_string(s.closure_hit_rate).substr(0, 4).c_str() : "n/a",
                s.best_lag_frames, s.over_articulation);
    out.report.push_back({{"name", name}, {"file", reportName(a, a.tracks[k])}, {"method", tracks.method},
                          {"width_error_pct", s.width_error_pct}, {"opening_error_pct", s.opening_error_pct},
                          {"opening_r", s.opening_r}, {"closure_hit_rate", closureRate}, {"closures", s.closures},
                          {"best_lag_frames", s.best_lag_frames}, {"best_lag_r", s.best_lag_r},
                          {"over_articulation", s.over_articulation}, {"frames", s.frames},
                          {"series", seriesJson(series)}});
  }
  return out;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  app.add_option("--reference", a->reference, "Traced keys of every frame (the actor's mouth)")->required();
  app.add_option("tracks", a->tracks, "Tracks files (phonoscope sync) to score")->required();
  app.add_option("--names", a->names, "Names of the tracks files, in order")->delimiter(',');
  app.add_option("--phonemes", a->phonemes, "Phone timings (TSV, TextGrid, Rhubarb JSON) for closure hits");
  app.add_option("--transcript", a->transcript, "Transcript aligned to --audio for closure hits");
  app.add_option("--audio", a->audio, "The sound track (accents on the plot; alignment of --transcript)");
  app.add_option("-o,--output", a->report, "JSON report");
  app.add_option("--plot", a->plot, "PNG plot of the openings over time");
  app.add_option("--video", a->video, "Side-by-side video: --source next to each sync rendered, with the sound");
  app.add_option("--source", a->source, "The actor's video for --video");
  app.add_option("--view", a->view, "View of the rendered panels (front, side, three-quarter, mouth)")
      ->capture_default_str();
  return [a]() {
    if (!a->names.empty() && a->names.size() != a->tracks.size())
      throw UsageError("--names: " + std::to_string(a->names.size()) + " names for " +
                       std::to_string(a->tracks.size()) + " tracks files");
    if (!a->transcript.empty() && a->audio.empty()) throw UsageError("--transcript needs --audio");
    if (a->video.empty() != a->source.empty()) throw UsageError("--video and --source go together");
    render::View view;
    try {
      view = render::parseView(a->view);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    if (view == render::View::Split) throw UsageError("--view: split does not fit a side-by-side panel");
    const bool force = commonOptions().force;
    // Existing outputs are refused before the work; all are written, then committed.
    std::optional<AtomicOutput> plot, video;
    if (!a->report.empty() && a->report != "-" && fs::exists(a->report) && !force)
      throw std::runtime_error(a->report + ": output exists (use --force to overwrite)");
    if (!a->plot.empty()) plot.emplace(a->plot, force);
    if (!a->video.empty()) video.emplace(a->video, force);
    if (!a->source.empty()) requireReadableFile(a->source, "video");
    face::MouthModel model(face::defaultRig());
    speechmap::MouthSeries reference = referenceSeries(a->reference, model);
    std::optional<audio::Audio> sound;
    if (!a->audio.empty()) sound = audio::readSoundTrack(a->audio);
    const std::vector<int> bilabials = bilabialFrames(phonesOf(*a, sound), reference.fps);
    nlohmann::json report = {{"reference", reportName(*a, a->reference)}, {"frames", reference.opening_mm.size()},
                             {"bilabial_frames", bilabials},
                             {"reference_series", seriesJson(reference)}};
    const Scored scored = scoreSyncs(*a, model, reference, bilabials);
    report["syncs"] = scored.report;
    const std::vector<std::string>& names = scored.names;
    for (size_t k = 1; k < scored.scores.size(); ++k) {
      report["differences"].push_back(difference(names[0], scored.scores[0], names[k], scored.scores[k]));
      std::printf("%s\n", differenceLine(names[0], scored.scores[0], names[k], scored.scores[k]).c_str());
    }
    if (plot) {
      std::vector<int> accents;
      if (sound)
        for (const auto& accent : audio::analyse(*sound, reference.fps).accents) accents.push_back(accent.frame);
      drawPlot(plot->temporary().string(), reference, scored.candidates, names, accents);
    }
    if (video) {
      SideBySideOptions options;
      options.source = a->source;
      options.audio = a->audio;
      options.view = view;
      if (view == render::View::Mouth) options.source_crop = mouthCrop(a->reference);
      Progress progress("side by side");
      options.progress = [&](double f) { progress.update(f); };
      writeSideBySide(scored.syncs, names, options, video->temporary().string());
    }
    if (!a->report.empty()) writeTextOutput(a->report, report.dump(1) + "\n", force);
    if (plot) plot->commit();
    if (video) video->commit();
    return 0;
  };
}

}  // namespace

PHONOSCOPE_COMMAND("compare", "Score syncs against the traced mouth: errors, r, lag, closures, over-articulation", setup);

}  // namespace phonoscope::app
