#include "speechmap/learn.h"

#include "common/frames.h"
#include "common/statistics.h"
#include "face/measurements.h"
#include "speechmap/measure.h"
#include "speechmap/phonetic.h"
#include "speechmap/seal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace phonoscope::speechmap {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The frames a phone sounds on, clamped to the clip.
std::pair<int, int> framesOf(const PhoneInterval& p, const FrameTracks& mouth) {
  const int first = std::clamp(common::frameAt(p.start_s, mouth.fps), 0, mouth.frame_count - 1);
  const int last = std::clamp(common::frameAt(std::max(p.start_s, p.end_s - 1e-6), mouth.fps), first,
                              mouth.frame_count - 1);
  return {first, last};
}

// The frame that shows a phone's shape: a vowel's most open, a closure's least open, the
// middle of any other.
int tellingFrame(const PhoneInterval& p, const std::string& cls, const LearningClip& clip,
                 const std::vector<double>& opening) {
  const auto [first, last] = framesOf(p, clip.mouth);
  int best = (first + last) / 2;
  const bool open = isVowelPhone(p.phone), closed = cls == "closed";
  if (!open && !closed) return best;
  for (int f = std::max(0, first - closed); f <= std::min(clip.mouth.frame_count - 1, last + closed); ++f)
    if (closed ? opening[f] < opening[best] : opening[f] > opening[best]) best = f;
  return best;
}

using Samples = std::map<std::string, std::map<std::string, std::vector<double>>>;  // class -> parameter -> values

void sampleFrame(const FrameTracks& mouth, int frame, const std::string& cls, Samples& samples) {
  for (const auto& [name, values] : mouth.tracks) samples[cls][name].push_back(values[frame]);
}

// Every class's tensions at its phones' telling frames, and rest's in the silences.
Samples classSamples(const std::vector<LearningClip>& clips, const VisemeTable& base,
                     const std::vector<std::vector<double>>& openings) {
  Samples samples;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const LearningClip& clip = clips[c];
    std::vector<bool> sounding(clip.mouth.frame_count, false);
    for (const PhoneInterval& p : clip.phones) {
      const std::string cls = base.classOf(p.phone);
      if (cls.empty()) continue;
      sampleFrame(clip.mouth, tellingFrame(p, cls, clip, openings[c]), cls, samples);
      const auto [first, last] = framesOf(p, clip.mouth);
      for (int f = std::max(0, first - 2); f <= std::min(clip.mouth.frame_count - 1, last + 2); ++f) sounding[f] = true;
    }
    for (int f = 0; f < clip.mouth.frame_count; ++f)
      if (!sounding[f]) sampleFrame(clip.mouth, f, "rest", samples);
  }
  return samples;
}

// A muscle's left and right tensions averaged: a table for any speaker is symmetric.
void symmetrise(std::map<std::string, double>& tensions) {
  for (auto& [name, value] : tensions) {
    if (name.size() < 2 || name.compare(name.size() - 2, 2, "_l") != 0) continue;
    auto right = tensions.find(name.substr(0, name.size() - 2) + "_r");
    if (right != tensions.end()) value = right->second = 0.5 * (value + right->second);
  }
}

void learnTargets(VisemeTable& table, const Samples& samples, int min_occurrences, double prior_weight) {
  for (auto& [cls, vc] : table.classes) {
    auto it = samples.find(cls);
    if (it == samples.end() || it->second.empty() || int(it->second.begin()->second.size()) < min_occurrences)
      continue;
    for (const auto& [name, values] : it->second) {
      if (std::find(table.parameters.begin(), table.parameters.end(), name) == table.parameters.end()) continue;
      const double n = double(values.size()), k = prior_weight;
      const double prior = vc.tensions.count(name) ? vc.tensions.at(name) : 0.0;
      vc.tensions[name] = std::clamp((n * median(values) + k * prior) / (n + k), 0.0, 1.0);
    }
    symmetrise(vc.tensions);
  }
}

double openingOf(const std::map<std::string, double>& pose, const face::MouthModel& model) {
  return face::measureMouth(model, face::Pose(pose.begin(), pose.end())).height_mm;
}

// The vowels' emphasis gains: least squares (lightly damped) of opening ratio - 1 against
// loudness and duration, each less its median over the clip.
void learnEmphasis(VisemeTable& table, const std::vector<LearningClip>& clips,
                   const std::vector<std::vector<double>>& openings, const face::MouthModel& model) {
  std::vector<Eigen::Vector2d> x;
  std::vector<double> y;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const LearningClip& clip = clips[c];
    if (clip.sound_opening.empty()) continue;
    VisemeTable unit = table;
    unit.timing.loudness_gain = 1, unit.timing.duration_gain = 0;
    const std::vector<double> loud = emphasisOf(clip.phones, unit, clip.sound_opening, clip.mouth.fps);
    unit.timing.loudness_gain = 0, unit.timing.duration_gain = 1;
    const std::vector<double> length = emphasisOf(clip.phones, unit, clip.sound_opening, clip.mouth.fps);
    for (std::size_t i = 0; i < clip.phones.size(); ++i) {
      const std::string cls = table.classOf(clip.phones[i].phone);
      if (!isVowelPhone(clip.phones[i].phone) || cls.empty()) continue;
      const double target = openingOf(table.preset(cls), model);
      if (target < 1) continue;
      const double seen = openings[c][tellingFrame(clip.phones[i], cls, clip, openings[c])];
      x.emplace_back(loud[i] - 1, length[i] - 1);  // the emphasis at unit gain, less 1: the centred feature
      y.push_back(seen / target - 1);
    }
  }
  if (x.size() < 6) return;
  Eigen::Matrix2d a = 1e-3 * Eigen::Matrix2d::Identity();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) a += x[i] * x[i].transpose(), b += x[i] * y[i];
  const Eigen::Vector2d g = a.ldlt().solve(b);
  table.timing.loudness_gain = std::clamp(g.x(), -10.0, 10.0);
  table.timing.duration_gain = std::clamp(g.y(), -100.0, 100.0);
}

double meanR(const std::vector<LearningClip>& clips, const VisemeTable& table, const face::MouthModel& model,
             double* over_articulation = nullptr) {
  double r = 0, oa = 0;
  for (const LearningClip& clip : clips) {
    const LearningScore s = scoreTable(clip, table, model);
    r += s.opening_r, oa += s.over_articulation;
  }
  if (over_articulation) *over_articulation = oa / double(clips.size());
  return r / double(clips.size());
}

// The lead and the blending that follow the mouths best.
void learnTiming(VisemeTable& table, const std::vector<LearningClip>& clips, const face::MouthModel& model,
                 const LearnOptions& options) {
  VisemeTable best = table;
  double bestR = -2;
  const std::vector<std::pair<double, double>> rates{{0, 0}, {12, 18}, {20, 30}, {30, 45}};  // 0, 0: plain keys
  for (double lead : options.leads_s)
    for (const auto& [anticipation, carryover] : rates) {
      VisemeTable t = table;
      t.timing.lead_s = lead;
      t.timing.coarticulation = anticipation > 0;
      if (t.timing.coarticulation) t.timing.anticipation_per_s = anticipation, t.timing.carryover_per_s = carryover;
      const double r = meanR(clips, t, model);
      if (r > bestR + 1e-6) bestR = r, best = t;
    }
  table = best;
}

}  // namespace

LearningScore scoreTable(const LearningClip& clip, const VisemeTable& table, const face::MouthModel& model) {
  const FrameTracks& mouth = clip.mouth;
  PhoneticOptions o = timedOptions(table.timing, mouth.fps);
  if (!clip.sound_opening.empty()) o.emphasis = emphasisOf(clip.phones, table, clip.sound_opening, mouth.fps);
  FrameTracks sync = sampleTracks(phoneticTracks(clip.phones, table, mouth.fps, mouth.frame_count, o), mouth.fps,
                                  mouth.frame_count, "phonetic");
  sealLips(sync, bilabialFrames(clip.phones, mouth.fps), model);
  const std::vector<double> a = measureTracks(sync, model).opening_mm, b = measureTracks(mouth, model).opening_mm;
  const double moved = common::totalVariation(b);
  return {common::pearson(a, b), moved > 0 ? common::totalVariation(a) / moved : 0};
}

VisemeTable learnVisemeTable(const std::vector<LearningClip>& clips, const VisemeTable& base,
                             const face::MouthModel& model, const LearnOptions& options) {
  if (clips.empty()) throw std::invalid_argument("nothing to learn from: no clips");
  std::vector<std::vector<double>> openings;
  for (const LearningClip& clip : clips) {
    if (clip.phones.empty()) throw std::invalid_argument(clip.name + ": no phones to learn from");
    openings.push_back(measureTracks(clip.mouth, model).opening_mm);
  }
  VisemeTable table = base;
  learnTargets(table, classSamples(clips, base, openings), options.min_occurrences, options.prior_weight);
  table.timing.articulation = 1;
  table.timing.loudness_gain = table.timing.duration_gain = 0;
  learnEmphasis(table, clips, openings, model);
  learnTiming(table, clips, model, options);
  double moved = 1;
  meanR(clips, table, model, &moved);
  if (moved > 0) table.timing.articulation = std::clamp(1 / moved, 0.5, 1.5);
  std::string names;
  for (const LearningClip& clip : clips) names += (names.empty() ? "" : ", ") + clip.name;
  table.about = "Learned by phonoscope learn from " + std::to_string(clips.size()) + " clip(s): " + names +
                " (on top of: " + base.about.substr(0, 80) + (base.about.size() > 80 ? "..." : "") + ")";
  return table;
}

}  // namespace phonoscope::speechmap
