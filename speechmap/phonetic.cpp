#include "speechmap/phonetic.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <stdexcept>

namespace phonoscope::speechmap {

namespace {

const char* const kClosed = "closed";
const char* const kRest = "rest";

// A stretch of the sound track with one viseme class: a phone, or rest in a pause.
struct Segment {
  double start_s, end_s;
  std::string cls;
  double emphasis = 1;  // the phone's shape scale (PhoneticOptions::emphasis)
  double centre_s() const { return (start_s + end_s) / 2; }
};

std::vector<Segment> segmentsOf(const std::vector<PhoneInterval>& phones,
                                const VisemeTable& table, double duration_s,
                                double min_pause_s, const std::vector<double>& emphasis) {
  std::vector<Segment> out;
  double previousEnd = 0.0;
  for (std::size_t i = 0; i < phones.size(); ++i) {
    const PhoneInterval& p = phones[i];
    std::string cls = table.classOf(p.phone);
    if (cls.empty()) {
      char at[32];
      std::snprintf(at, sizeof at, "%.3f", p.start_s);
      throw std::runtime_error("phone '" + p.phone + "' (at " + at +
                               " s) is not in the viseme table");
    }
    if (out.empty() ? p.start_s > 0 : p.start_s - previousEnd >= min_pause_s)
      out.push_back({previousEnd, p.start_s, kRest});
    out.push_back({p.start_s, p.end_s, cls, i < emphasis.size() ? emphasis[i] : 1.0});
    previousEnd = p.end_s;
  }
  if (out.empty() || duration_s > previousEnd)
    out.push_back({previousEnd, std::max(duration_s, previousEnd), kRest});
  return out;
}

struct Hold {
  int first, last;  // frames of a closed mouth, inclusive
};

int clampFrame(long frame, int frame_count) {
  return int(std::clamp<long>(frame, 0, std::max(0, frame_count - 1)));
}

// Frames showing a closed phone: from its (led) start for at least min_closed_frames.
Hold closedHold(const Segment& s, double fps, int frame_count, const PhoneticOptions& o) {
  int first = clampFrame(std::lround(s.start_s * fps - o.lead_frames), frame_count);
  int last = std::max(first + std::max(1, o.min_closed_frames) - 1,
                      int(std::ceil(s.end_s * fps - o.lead_frames)) - 1);
  return {first, clampFrame(last, frame_count)};
}

std::map<std::string, double> scaledPreset(const VisemeTable& table, const std::string& cls,
                                           double articulation) {
  std::map<std::string, double> rest = table.preset(kRest);
  std::map<std::string, double> values = table.preset(cls);
  for (auto& [p, v] : values) v = std::clamp(rest[p] + articulation * (v - rest[p]), 0.0, 1.0);
  return values;
}

// A key wanted at a frame; where several fall on one frame the best one stays.
struct Candidate {
  int frame;
  std::string cls;
  int priority;  // closed 3, phone 2, rest 1
  double duration_s;
  double centre_s;
  double emphasis;
};

bool better(const Candidate& a, const Candidate& b) {
  return a.priority != b.priority ? a.priority > b.priority : a.duration_s > b.duration_s;
}

std::vector<Candidate> candidatesOf(const std::vector<Segment>& segments, double fps,
                                    int frame_count, const PhoneticOptions& o,
                                    std::vector<Hold>& holds) {
  std::vector<Candidate> out;
  const auto led = [&](double t) { return std::lround(t * fps - o.lead_frames); };
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const double duration = s.end_s - s.start_s;
    if (s.cls == kClosed) {
      Hold h = closedHold(s, fps, frame_count, o);
      holds.push_back(h);
      out.push_back({h.first, s.cls, 3, duration, s.centre_s(), 1.0});
      out.push_back({h.last, s.cls, 3, duration, s.centre_s(), 1.0});
    } else if (s.cls == kRest) {
      // Rest from just after the sound stops to just before it starts again.
      int first = i == 0 ? 0 : clampFrame(led(s.start_s) + 1, frame_count);
      int last = i + 1 == segments.size() ? frame_count - 1
                                          : clampFrame(led(s.end_s) - 1, frame_count);
      if (last < first) first = last = clampFrame(led(s.centre_s()), frame_count);
      out.push_back({first, s.cls, 1, duration, s.centre_s(), 1.0});
      out.push_back({last, s.cls, 1, duration, s.centre_s(), 1.0});
    } else {
      out.push_back({clampFrame(led(s.centre_s()), frame_count), s.cls, 2, duration, s.centre_s(), s.emphasis});
    }
  }
  return out;
}

// A phone's key that lands on a closed hold moves to the frame next to it, on the side
// where the phone sounds; a rest key there is dropped (the mouth is closed anyway).
bool moveOffHolds(Candidate& c, double centre_frame, const std::vector<Hold>& holds,
                  int frame_count) {
  for (const Hold& h : holds) {
    if (c.priority == 3 || c.frame < h.first || c.frame > h.last) continue;
    if (c.priority == 1) return false;
    const int moved = centre_frame < h.first ? h.first - 1 : h.last + 1;
    if (moved < 0 || moved >= frame_count) return false;
    c.frame = moved;
  }
  return true;
}

TrackSet keyedTracks(const std::vector<Segment>& segments, const VisemeTable& table, double fps,
                     int frame_count, const PhoneticOptions& o) {
  std::vector<Hold> holds;
  std::vector<Candidate> candidates = candidatesOf(segments, fps, frame_count, o, holds);
  std::map<int, Candidate> chosen;
  for (Candidate c : candidates) {
    if (!moveOffHolds(c, c.centre_s * fps - o.lead_frames, holds, frame_count)) continue;
    auto it = chosen.find(c.frame);
    if (it == chosen.end()) chosen.emplace(c.frame, c);
    else if (better(c, it->second)) it->second = c;
  }
  TrackSet tracks;
  for (const auto& [frame, c] : chosen)
    for (const auto& [p, v] : scaledPreset(table, c.cls, o.articulation * c.emphasis))
      tracks[p].add({frame, v, o.ease});
  return tracks;
}

// Cohen & Massaro (1993) dominance: alpha exp(-theta |tau|), theta by direction.
double dominance(const Segment& s, double alpha, double t, const PhoneticOptions& o) {
  const double tau = t - s.centre_s();
  const double theta = tau < 0 ? o.anticipation_per_s : o.carryover_per_s;
  return alpha * std::exp(-theta * std::fabs(tau));
}

TrackSet blendedTracks(const std::vector<Segment>& segments, const VisemeTable& table,
                       double fps, int frame_count, const PhoneticOptions& o) {
  std::vector<std::map<std::string, double>> targets;
  std::vector<double> alphas;
  for (const Segment& s : segments) {
    targets.push_back(scaledPreset(table, s.cls, o.articulation * s.emphasis));
    alphas.push_back(table.classes.at(s.cls).dominance);
  }
  std::vector<Hold> holds;
  for (const Segment& s : segments)
    if (s.cls == kClosed) holds.push_back(closedHold(s, fps, frame_count, o));
  const std::map<std::string, double> closed = scaledPreset(table, kClosed, o.articulation);

  TrackSet tracks;
  for (int f = 0; f < frame_count; ++f) {
    const bool held = std::any_of(holds.begin(), holds.end(),
                                  [&](const Hold& h) { return f >= h.first && f <= h.last; });
    std::map<std::string, double> value;
    if (held) {
      value = closed;
    } else {
      const double t = (f + o.lead_frames) / fps;  // the sound this frame anticipates
      double total = 0.0;
      for (std::size_t i = 0; i < segments.size(); ++i) {
        const double d = dominance(segments[i], alphas[i], t, o);
        total += d;
        for (const auto& [p, v] : targets[i]) value[p] += d * v;
      }
      for (auto& [p, v] : value) v = total > 0 ? v / total : 0.0;
    }
    for (const auto& [p, v] : value) tracks[p].add({f, v, Ease::Linear});
  }
  return tracks;
}

}  // namespace

TrackSet phoneticTracks(const std::vector<PhoneInterval>& phones, const VisemeTable& table,
                        double fps, int frame_count, const PhoneticOptions& options) {
  if (!(fps > 0)) throw std::invalid_argument("fps must be > 0");
  if (frame_count <= 0) return {};
  if (!table.classes.count(kClosed))
    throw std::runtime_error("the viseme table has no 'closed' class");
  const std::vector<Segment> segments =
      segmentsOf(phones, table, frame_count / fps, options.min_pause_s, options.emphasis);
  return options.coarticulation ? blendedTracks(segments, table, fps, frame_count, options)
                                : keyedTracks(segments, table, fps, frame_count, options);
}

PhoneticOptions timedOptions(const VisemeTiming& t, double fps) {
  PhoneticOptions o;
  o.lead_frames = t.lead_s * fps;
  o.min_closed_frames = t.min_closed_frames;
  o.articulation = t.articulation;
  o.coarticulation = t.coarticulation;
  o.anticipation_per_s = t.anticipation_per_s;
  o.carryover_per_s = t.carryover_per_s;
  return o;
}

bool isVowelPhone(const std::string& phone) {
  std::string p;
  for (char c : phone)
    if (!std::isdigit(static_cast<unsigned char>(c))) p += char(std::toupper(static_cast<unsigned char>(c)));
  static const std::vector<std::string> vowels{"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER",
                                               "EY", "IH", "IY", "OW", "OY", "UH", "UW"};
  return std::find(vowels.begin(), vowels.end(), p) != vowels.end();
}

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The sound's opening at a phone's loudest frame.
double loudestOpening(const PhoneInterval& p, const std::vector<double>& opening, double fps) {
  double top = 0;
  const int first = int(std::floor(p.start_s * fps)), last = int(std::ceil(p.end_s * fps));
  for (int f = std::max(0, first); f <= last && f < int(opening.size()); ++f) top = std::max(top, opening[f]);
  return top;
}

}  // namespace

std::vector<double> emphasisOf(const std::vector<PhoneInterval>& phones, const VisemeTable& table,
                               const std::vector<double>& opening, double fps) {
  std::vector<double> loud, length;
  for (const PhoneInterval& p : phones)
    if (isVowelPhone(p.phone)) loud.push_back(loudestOpening(p, opening, fps)), length.push_back(p.end_s - p.start_s);
  const double o0 = median(loud), d0 = median(length);
  std::vector<double> out;
  for (const PhoneInterval& p : phones) {
    const double e = 1 + table.timing.loudness_gain * (loudestOpening(p, opening, fps) - o0) +
                     table.timing.duration_gain * (p.end_s - p.start_s - d0);
    out.push_back(isVowelPhone(p.phone) ? std::clamp(e, 0.5, 1.5) : 1.0);
  }
  return out;
}

std::vector<std::string> frameVisemes(const std::vector<PhoneInterval>& phones, const VisemeTable& table,
                                      double fps, int frame_count) {
  std::vector<std::string> visemes;
  std::size_t next = 0;
  for (int f = 0; f < frame_count; ++f) {
    const double t = (f + 0.5) / fps;
    while (next < phones.size() && phones[next].end_s <= t) ++next;
    const bool sounding = next < phones.size() && phones[next].start_s <= t;
    visemes.push_back(sounding ? table.classOf(phones[next].phone) : kRest);
  }
  return visemes;
}

ExposureSheet phoneticExposureSheet(const std::vector<PhoneInterval>& phones,
                                    const VisemeTable& table, double fps, int frame_count,
                                    const TrackSet& keys) {
  ExposureSheet sheet = blankExposureSheet(fps, frame_count);
  if (frame_count <= 0) return sheet;
  const auto append = [](std::string& field, const std::string& text) {
    field += (field.empty() ? "" : " ") + text;
  };
  for (std::size_t i = 0; i < phones.size(); ++i) {
    const PhoneInterval& p = phones[i];
    ExposureRow& row = sheet.rows[clampFrame(long(std::floor(p.start_s * fps + 1e-9)), frame_count)];
    append(row.phoneme, p.phone);
    const bool wordStarts = !p.word.empty() &&
                            (i == 0 || phones[i - 1].word != p.word ||
                             p.start_s - phones[i - 1].end_s > 1e-6);
    if (wordStarts) append(row.word, p.word);
  }
  const std::vector<std::string> visemes = frameVisemes(phones, table, fps, frame_count);
  for (ExposureRow& row : sheet.rows) row.viseme = visemes[row.frame];
  for (const auto& [name, track] : keys)
    for (const TensionKey& k : track.keys)
      if (k.frame >= 0 && k.frame < frame_count) sheet.rows[k.frame].key = true;
  return sheet;
}

}  // namespace phonoscope::speechmap
