#include "speechmap/timeline.h"

#include "common/text.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace phonoscope::speechmap {

namespace {
constexpr double kPi = 3.14159265358979323846;

const std::pair<Ease, const char*> kEaseNames[] = {
    {Ease::Linear, "linear"},
    {Ease::EaseIn, "ease-in"},
    {Ease::EaseOut, "ease-out"},
    {Ease::EaseInOut, "ease-in-out"},
};

double interpolate(double from, double to, Ease ease, double t) {
  return from + (to - from) * easeWeight(ease, t);
}
}  // namespace

// Thesis A.1: the four interpolation selections.
double easeWeight(Ease ease, double t) {
  t = std::clamp(t, 0.0, 1.0);
  switch (ease) {
    case Ease::Linear: return t;
    case Ease::EaseIn: return 1.0 - std::cos(kPi * t / 2.0);
    case Ease::EaseOut: return std::sin(kPi * t / 2.0);
    case Ease::EaseInOut: return (1.0 - std::cos(kPi * t)) / 2.0;
  }
  return t;
}

std::string easeName(Ease ease) {
  for (const auto& [e, name] : kEaseNames)
    if (e == ease) return name;
  return "ease-in-out";
}

Ease parseEase(const std::string& name) {
  for (const auto& [e, text] : kEaseNames)
    if (name == text) return e;
  throw std::invalid_argument("unknown ease '" + name +
                              "' (linear, ease-in, ease-out, ease-in-out)");
}

void TensionTrack::add(TensionKey key) {
  auto at = std::lower_bound(keys.begin(), keys.end(), key.frame,
                             [](const TensionKey& k, int frame) { return k.frame < frame; });
  if (at != keys.end() && at->frame == key.frame)
    *at = key;
  else
    keys.insert(at, key);
}

double TensionTrack::evaluate(double frame) const {
  if (keys.empty()) return 0.0;
  auto next = std::upper_bound(keys.begin(), keys.end(), frame,
                               [](double f, const TensionKey& k) { return f < k.frame; });
  if (next == keys.begin()) return keys.front().value;
  if (next == keys.end()) return keys.back().value;
  const TensionKey& from = *(next - 1);
  double t = (frame - from.frame) / double(next->frame - from.frame);
  return interpolate(from.value, next->value, next->ease, t);
}

std::map<std::string, double> snapshot(const TrackSet& tracks, double frame) {
  std::map<std::string, double> values;
  for (const auto& [name, track] : tracks) values[name] = track.evaluate(frame);
  return values;
}

// Thesis 6.3.2: the current value of a parameter file from its phases.
double PhaseTrack::evaluate(double frame) const {
  double held = initial;
  for (const Phase& p : phases) {
    if (frame <= p.start_frame) return held;
    if (frame < p.finish_frame)
      return interpolate(held, p.value, p.ease,
                         (frame - p.start_frame) / double(p.finish_frame - p.start_frame));
    held = p.value;
  }
  return held;
}

std::map<std::string, double> snapshot(const PhaseSet& phases, double frame) {
  std::map<std::string, double> values;
  for (const auto& [name, track] : phases) values[name] = track.evaluate(frame);
  return values;
}

TensionTrack trackFromPhases(const PhaseTrack& phases) {
  TensionTrack track;
  if (phases.phases.empty()) {
    track.keys.push_back({0, phases.initial, Ease::Linear});
    return track;
  }
  double held = phases.initial;
  for (const Phase& p : phases.phases) {
    if (track.keys.empty() || track.keys.back().frame != p.start_frame)
      track.keys.push_back({p.start_frame, held, Ease::Linear});  // hold up to the phase
    track.keys.push_back({p.finish_frame, p.value, p.ease});
    held = p.value;
  }
  return track;
}

PhaseTrack phasesFromTrack(const TensionTrack& track) {
  PhaseTrack phases;
  if (track.keys.empty()) return phases;
  phases.initial = track.keys.front().value;
  for (std::size_t i = 1; i < track.keys.size(); ++i) {
    const TensionKey& from = track.keys[i - 1];
    const TensionKey& to = track.keys[i];
    phases.phases.push_back({from.frame, to.frame, to.value, to.ease});
  }
  return phases;
}

namespace {
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

void parsePhaseLine(const std::vector<std::string>& w, const std::string& where,
                    PhaseTrack& track) {
  if (w.size() < 3 || w.size() > 4)
    throw std::runtime_error(where + ": expected START_FRAME FINISH_FRAME VALUE [EASE]");
  Phase p;
  p.start_frame = common::parseFrame(w[0], where);
  p.finish_frame = common::parseFrame(w[1], where);
  p.value = common::parseNumber(w[2], where);
  if (w.size() == 4) {
    try {
      p.ease = parseEase(w[3]);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
  }
  if (p.start_frame < 0) throw std::runtime_error(where + ": negative start frame");
  if (p.finish_frame <= p.start_frame)
    throw std::runtime_error(where + ": finish frame must be after the start frame");
  if (!track.phases.empty() && p.start_frame < track.phases.back().finish_frame)
    throw std::runtime_error(where + ": phase starts before the previous phase finishes");
  track.phases.push_back(p);
}
}  // namespace

PhaseSet parsePhases(const std::string& text, const std::string& name) {
  PhaseSet set;
  PhaseTrack* current = nullptr;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string where = name + ":" + std::to_string(number);
    std::vector<std::string> w = words(line.substr(0, line.find('#')));
    if (w.empty()) continue;
    if (w[0] == "parameter") {
      if (w.size() != 2 && !(w.size() == 4 && w[2] == "initial"))
        throw std::runtime_error(where + ": expected 'parameter NAME [initial VALUE]'");
      if (set.count(w[1])) throw std::runtime_error(where + ": parameter '" + w[1] + "' repeated");
      current = &set[w[1]];
      if (w.size() == 4) current->initial = common::parseNumber(w[3], where);
      continue;
    }
    if (!current) throw std::runtime_error(where + ": phase before any 'parameter' line");
    parsePhaseLine(w, where, *current);
  }
  return set;
}

std::string formatPhases(const PhaseSet& phases) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "# phonoscope parameter phases: START_FRAME FINISH_FRAME VALUE EASE\n";
  for (const auto& [name, track] : phases) {
    out << "parameter " << name;
    if (track.initial != 0.0) out << " initial " << track.initial;
    out << "\n";
    for (const Phase& p : track.phases)
      out << p.start_frame << " " << p.finish_frame << " " << p.value << " " << easeName(p.ease)
          << "\n";
  }
  return out.str();
}

PhaseSet readPhaseFile(const std::string& path) {
  return parsePhases(common::readTextFile(path), path);
}

}  // namespace phonoscope::speechmap
