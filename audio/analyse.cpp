// The exposure-sheet analysis: pauses (silence with hysteresis), voiced stretches, accents
// (syllable nuclei, thesis 5.3.1) and the audio-only mouth opening, from the short-time
// features.
#include "audio/detail/features.h"
#include "common/frames.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::audio {
namespace {

// Robust levels of the track: the noise floor and the level of loud speech.
struct Levels {
  double noise_db = 0, speech_db = 0;
};

double percentile(std::vector<float> values, double fraction) {
  if (values.empty()) return 0;
  size_t k = static_cast<size_t>(fraction * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// Runs of equal flags as [first, last] index pairs, in order.
struct Run {
  size_t first, last;
  bool value;
  size_t length() const { return last - first + 1; }
};

std::vector<Run> runs(const std::vector<bool>& flags) {
  std::vector<Run> out;
  for (size_t i = 0; i < flags.size(); ++i) {
    if (out.empty() || out.back().value != flags[i])
      out.push_back({i, i, flags[i]});
    else
      out.back().last = i;
  }
  return out;
}

// Flips runs of `value` shorter than `min_frames`, unless the run is the whole track.
void dropShortRuns(std::vector<bool>& flags, bool value, size_t min_frames) {
  for (const Run& r : runs(flags))
    if (r.value == value && r.length() < min_frames && r.length() < flags.size())
      std::fill(flags.begin() + r.first, flags.begin() + r.last + 1, !value);
}

size_t framesFor(double seconds, double hop_s) {
  return static_cast<size_t>(std::max(1.0, std::round(seconds / hop_s)));
}

// Silence with hysteresis: a frame turns silent below the silence level and turns back to
// speech only above it plus the hysteresis; then speech bursts shorter than min_speech_s
// are silenced and silences shorter than min_pause_s (stop closures) are filled.
std::vector<bool> silentFrames(const Features& f, const Levels& levels, const AnalysisOptions& o) {
  std::vector<bool> silent(f.size(), true);
  const double silence_db =
      std::max(levels.noise_db + o.silence_margin_db, levels.speech_db - o.silence_depth_db);
  if (levels.speech_db <= silence_db + o.silence_hysteresis_db) return silent;  // no speech
  bool state = true;
  for (size_t i = 0; i < f.size(); ++i) {
    if (state && f.speech_db[i] > silence_db + o.silence_hysteresis_db) state = false;
    if (!state && f.speech_db[i] < silence_db) state = true;
    silent[i] = state;
  }
  dropShortRuns(silent, false, framesFor(o.min_speech_s, f.hop_s));
  dropShortRuns(silent, true, framesFor(o.min_pause_s, f.hop_s));
  return silent;
}

// Voicing with hysteresis on the periodicity, only where there is speech.
std::vector<bool> voicedFrames(const Features& f, const std::vector<bool>& silent,
                               const AnalysisOptions& o) {
  std::vector<bool> voiced(f.size(), false);
  bool state = false;
  for (size_t i = 0; i < f.size(); ++i) {
    double p = f.periodicity[i];
    state = !silent[i] && (state ? p >= o.voicing_off : p >= o.voicing_on);
    voiced[i] = state;
  }
  dropShortRuns(voiced, true, framesFor(o.min_voiced_s, f.hop_s));
  return voiced;
}

// Runs of `value` as time intervals; a hop stands for the hop_s around its centre.
std::vector<Interval> intervals(const std::vector<bool>& flags, bool value, const Features& f,
                                double duration_s) {
  std::vector<Interval> out;
  for (const Run& r : runs(flags))
    if (r.value == value)
      out.push_back({r.first == 0 ? 0.0 : f.time_s(r.first) - f.hop_s / 2,
                     r.last + 1 == flags.size()
                         ? duration_s
                         : std::min(duration_s, f.time_s(r.last) + f.hop_s / 2)});
  return out;
}

// Three-frame moving average of the formant-band level (dB).
std::vector<float> smoothed(const std::vector<float>& v) {
  std::vector<float> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    size_t a = i > 0 ? i - 1 : i, b = i + 1 < v.size() ? i + 1 : i;
    out[i] = (v[a] + v[i] + v[b]) / 3;
  }
  return out;
}

// Syllable nuclei as peaks of the formant-band level (after de Jong & Wempe 2009): voiced,
// outside pauses, not far below the speech level, and separated from the neighbouring
// nucleus by a dip of at least min_accent_dip_db and by min_accent_spacing_s.
std::vector<size_t> nucleusFrames(const std::vector<float>& level, const std::vector<bool>& silent,
                                  const std::vector<bool>& voiced, double floor_db,
                                  const AnalysisOptions& o, double hop_s) {
  std::vector<size_t> peaks;
  const size_t spacing = framesFor(o.min_accent_spacing_s, hop_s);
  std::vector<size_t> silent_before(level.size() + 1, 0);  // silent frames before index i
  for (size_t i = 0; i < level.size(); ++i) silent_before[i + 1] = silent_before[i] + silent[i];
  for (size_t i = 1; i + 1 < level.size(); ++i) {
    if (silent[i] || !voiced[i] || level[i] < floor_db) continue;
    if (!(level[i] > level[i - 1] && level[i] >= level[i + 1])) continue;
    bool keep = true;
    while (!peaks.empty()) {
      size_t p = peaks.back();
      if (silent_before[i] > silent_before[p]) break;  // a pause separates them
      float dip = *std::min_element(level.begin() + p, level.begin() + i + 1);
      if (std::min(level[p], level[i]) - dip >= o.min_accent_dip_db && i - p >= spacing) break;
      if (level[p] >= level[i]) {  // one syllable: the louder peak stands for it
        keep = false;
        break;
      }
      peaks.pop_back();
    }
    if (keep) peaks.push_back(i);
  }
  return peaks;
}

// Mouth opening per hop: formant-band level mapped onto 0..1 over opening_range_db below
// the speech level, closed in pauses, then a zero-phase first-order low-pass (the jaw's
// inertia, time constant opening_smoothing_s).
std::vector<double> openingPerHop(const std::vector<float>& level, const std::vector<bool>& silent,
                                  double top_db, const AnalysisOptions& o, double hop_s) {
  std::vector<double> open(level.size());
  for (size_t i = 0; i < level.size(); ++i)
    open[i] =
        silent[i]
            ? 0.0
            : std::clamp((level[i] - (top_db - o.opening_range_db)) / o.opening_range_db, 0.0, 1.0);
  const double a = std::exp(-hop_s / std::max(o.opening_smoothing_s, 1e-6));
  for (size_t i = 1; i < open.size(); ++i) open[i] = a * open[i - 1] + (1 - a) * open[i];
  for (size_t i = open.size(); i-- > 1;) open[i - 1] = a * open[i] + (1 - a) * open[i - 1];
  return open;
}

// Per-frame average of the hop values whose centres fall in the frame.
std::vector<double> perFrame(const std::vector<double>& per_hop, double hop_s, double fps,
                             double duration_s) {
  std::vector<double> sum(common::frameCount(duration_s, fps), 0.0);
  std::vector<int> count(sum.size(), 0);
  for (size_t i = 0; i < per_hop.size(); ++i) {
    int frame = common::frameAt(i * hop_s, fps);
    if (frame < 0 || frame >= static_cast<int>(sum.size())) continue;
    sum[frame] += per_hop[i];
    ++count[frame];
  }
  for (size_t n = 0; n < sum.size(); ++n) {
    if (count[n]) {
      sum[n] /= count[n];
    } else {  // frame shorter than a hop: nearest hop
      size_t i =
          std::min(per_hop.size() - 1, static_cast<size_t>(std::lround((n + 0.5) / fps / hop_s)));
      sum[n] = per_hop[i];
    }
  }
  return sum;
}

// Centre of a nucleus: the middle of the stretch around the peak where the level stays
// within plateau_db of the peak (the vowel's steady part, not only its loudest instant),
// bounded by the dips to the neighbouring nuclei (indices lo < peak < hi) and by pauses.
double nucleusCentre(const std::vector<float>& level, const std::vector<bool>& silent, size_t peak,
                     size_t lo, size_t hi, double plateau_db, double hop_s) {
  const float floor = level[peak] - static_cast<float>(plateau_db);
  auto inside = [&](size_t i) { return !silent[i] && level[i] >= floor; };
  size_t a = peak, b = peak;
  while (a > lo + 1 && inside(a - 1)) --a;
  while (b + 1 < hi && inside(b + 1)) ++b;
  return (a + b) * hop_s / 2;
}

// Onset of the syllable whose nucleus peaks at `peak`: the hop of the largest spectral flux
// in (lo, peak] after the last silent hop, placed between that hop and the one before it.
double onsetTime(const std::vector<float>& flux, const std::vector<bool>& silent, size_t lo,
                 size_t peak, double hop_s) {
  size_t first = lo + 1;
  for (size_t i = peak; i > lo; --i)
    if (silent[i]) {
      first = i + 1;
      break;
    }
  first = std::min(first, peak);
  size_t best = std::max_element(flux.begin() + first, flux.begin() + peak + 1) - flux.begin();
  return std::max(0.0, (best - 0.5) * hop_s);
}

// Index of the lowest level in (a, b).
size_t dipBetween(const std::vector<float>& level, size_t a, size_t b) {
  if (b <= a + 1) return a;
  return std::min_element(level.begin() + a + 1, level.begin() + b) - level.begin();
}

// The accents: nuclei placed at their centres, with onsets and strengths.
std::vector<Accent> accents(const Features& f, const std::vector<float>& level,
                            const std::vector<bool>& silent, const std::vector<bool>& voiced,
                            double top_db, const AnalysisOptions& o, double fps) {
  const std::vector<size_t> nuclei =
      nucleusFrames(level, silent, voiced, top_db - o.accent_floor_db, o, f.hop_s);
  float loudest = -1e30f;
  for (size_t i : nuclei) loudest = std::max(loudest, level[i]);
  std::vector<Accent> out;
  for (size_t k = 0; k < nuclei.size(); ++k) {
    size_t i = nuclei[k];
    size_t lo = k > 0 ? dipBetween(level, nuclei[k - 1], i) : 0;
    size_t hi = k + 1 < nuclei.size() ? dipBetween(level, i, nuclei[k + 1]) : level.size();
    double t = nucleusCentre(level, silent, i, lo, hi, o.nucleus_plateau_db, f.hop_s);
    out.push_back({t, common::frameAt(t, fps), std::pow(10.0, (level[i] - loudest) / 20.0),
                   std::min(t, onsetTime(f.flux, silent, lo, i, f.hop_s))});
  }
  return out;
}

// Options that would make the frame layout meaningless.
void checkOptions(const AnalysisOptions& o) {
  auto ordered = [](double low, double high) { return low > 0 && low < high; };
  if (!(o.analysis_rate_hz >= 8000 && o.hop_s > 0 && o.window_s >= o.hop_s &&
        ordered(o.speech_low_hz, o.speech_high_hz) && ordered(o.vowel_low_hz, o.vowel_high_hz) &&
        ordered(o.pitch_min_hz, o.pitch_max_hz) && o.opening_range_db > 0))
    throw std::invalid_argument("analyse: inconsistent AnalysisOptions");
}

}  // namespace

Analysis analyse(const Audio& input, double fps, const AnalysisOptions& o) {
  if (!(fps > 0) || !std::isfinite(fps)) throw std::invalid_argument("analyse: fps must be > 0");
  if (input.samples.empty() || !(input.rate_hz >= 1000 && input.rate_hz <= 1e6))
    throw std::invalid_argument("analyse: no audio, or a sample rate outside 1000..1000000 Hz");
  checkOptions(o);
  const Audio audio = resample(input, o.analysis_rate_hz);
  const Features f = shortTimeFeatures(audio, o);

  Analysis out;
  out.fps = fps;
  out.duration_s = input.duration_s();

  Levels levels{percentile(f.speech_db, 0.10), percentile(f.speech_db, 0.95)};
  const std::vector<bool> silent = silentFrames(f, levels, o);
  const std::vector<bool> voiced = voicedFrames(f, silent, o);
  out.pauses = intervals(silent, true, f, out.duration_s);
  out.voiced = intervals(voiced, true, f, out.duration_s);

  const std::vector<float> level = smoothed(f.vowel_db);
  std::vector<float> speaking;
  for (size_t i = 0; i < level.size(); ++i)
    if (!silent[i]) speaking.push_back(level[i]);
  const double top_db = percentile(speaking, 0.95);

  out.accents = accents(f, level, silent, voiced, top_db, o, fps);
  out.opening =
      perFrame(openingPerHop(level, silent, top_db, o, f.hop_s), f.hop_s, fps, out.duration_s);
  return out;
}

}  // namespace phonoscope::audio
