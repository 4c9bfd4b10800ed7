#include "compare/report.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phonoscope::compare {
namespace {

nlohmann::json seriesJson(const MouthSeries& s) { return {{"width_mm", s.width_mm}, {"opening_mm", s.opening_mm}}; }

nlohmann::json closureRate(const SyncScore& s) {
  return s.closures ? nlohmann::json(s.closure_hit_rate) : nlohmann::json();
}

// How the first sync does against another: gains and error drops (positive: the first is better).
nlohmann::json difference(const std::string& a, const SyncScore& sa, const std::string& b, const SyncScore& sb) {
  return {{"sync", a},
          {"against", b},
          {"opening_r_gain", sa.opening_r - sb.opening_r},
          {"opening_error_drop_pct", sb.opening_error_pct - sa.opening_error_pct},
          {"width_error_drop_pct", sb.width_error_pct - sa.width_error_pct},
          {"closure_hit_gain", sa.closures ? nlohmann::json(sa.closure_hit_rate - sb.closure_hit_rate) : nlohmann::json()}};
}

nlohmann::json scoreJson(const Candidate& c, const SyncScore& s, const MouthSeries& series) {
  return {{"name", c.name},
          {"file", c.file},
          {"method", c.tracks.method},
          {"width_error_pct", s.width_error_pct},
          {"opening_error_pct", s.opening_error_pct},
          {"opening_r", s.opening_r},
          {"closure_hit_rate", closureRate(s)},
          {"closures", s.closures},
          {"best_lag_frames", s.best_lag_frames},
          {"best_lag_r", s.best_lag_r},
          {"over_articulation", s.over_articulation},
          {"frames", s.frames},
          {"between_keys", {{"frames", s.between_keys.frames}, {"opening_r", s.between_keys.opening_r},
                            {"opening_error_pct", s.between_keys.opening_error_pct},
                            {"width_error_pct", s.between_keys.width_error_pct}}},
          {"series", seriesJson(series)}};
}

}  // namespace

Comparison compareSyncs(const MouthSeries& reference, const std::vector<int>& bilabial_frames,
                        std::vector<Candidate> candidates, const face::MouthModel& model) {
  CompareOptions options;
  options.rest_width_mm = model.restWidth();
  Comparison out{reference, bilabial_frames, std::move(candidates), {}, {}};
  for (const Candidate& c : out.candidates) {
    if (std::abs(c.tracks.fps - reference.fps) > 1e-9)
      throw std::runtime_error(c.file + ": " + std::to_string(c.tracks.fps) + " fps, the reference has " +
                               std::to_string(reference.fps));
    out.series.push_back(speechmap::measureTracks(c.tracks, model));
    out.scores.push_back(compareSync(out.series.back(), reference, bilabial_frames, options, c.tracks.key_frames));
  }
  return out;
}

std::string scoreTable(const Comparison& c) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %8s %8s %7s %7s %6s %5s %7s\n", "sync", "width%", "open%", "r", "r-keys",
                "sealed", "lag", "overart");
  out += line;
  for (std::size_t k = 0; k < c.candidates.size(); ++k) {
    const SyncScore& s = c.scores[k];
    std::snprintf(line, sizeof line, "%-12s %8.2f %8.2f %7.3f %7.3f %6s %5d %7.2f\n", c.candidates[k].name.c_str(),
                  s.width_error_pct, s.opening_error_pct, s.opening_r, s.between_keys.opening_r,
                  s.closures ? std::to_string(s.closure_hit_rate).substr(0, 4).c_str() : "n/a", s.best_lag_frames,
                  s.over_articulation);
    out += line;
  }
  const SyncScore& first = c.scores.front();
  for (std::size_t k = 1; k < c.scores.size(); ++k) {
    const SyncScore& s = c.scores[k];
    std::snprintf(line, sizeof line,
                  "%s vs %s: opening r %+.3f, opening error %+.2f and width error %+.2f points of rest width\n",
                  c.candidates[0].name.c_str(), c.candidates[k].name.c_str(), first.opening_r - s.opening_r,
                  first.opening_error_pct - s.opening_error_pct, first.width_error_pct - s.width_error_pct);
    out += line;
  }
  return out;
}

nlohmann::json reportJson(const Comparison& c, const std::string& reference_file) {
  nlohmann::json report = {{"reference", reference_file},
                           {"frames", c.reference.opening_mm.size()},
                           {"bilabial_frames", c.bilabial_frames},
                           {"reference_series", seriesJson(c.reference)}};
  report["syncs"] = nlohmann::json::array();
  for (std::size_t k = 0; k < c.candidates.size(); ++k)
    report["syncs"].push_back(scoreJson(c.candidates[k], c.scores[k], c.series[k]));
  for (std::size_t k = 1; k < c.scores.size(); ++k)
    report["differences"].push_back(difference(c.candidates[0].name, c.scores[0], c.candidates[k].name, c.scores[k]));
  return report;
}

}  // namespace phonoscope::compare
