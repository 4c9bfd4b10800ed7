// Tension timelines in frames: keys with the four interpolation modes of thesis A.1, tracks
// (one per face parameter), and the thesis' parameter data files (6.3.2, Fig. 45) whose
// phases (start frame, finish frame, value) drive any number of parameters at once.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace phonoscope::speechmap {

// Interpolation between two keys (thesis A.1), t in 0..1 from the earlier key to the later.
enum class Ease {
  Linear,     // t
  EaseIn,     // 1 - cos(pi t / 2): accelerates from rest
  EaseOut,    // sin(pi t / 2): decelerates into the key
  EaseInOut,  // (1 - cos(pi t)) / 2: both (the default: flesh has inertia)
};

double easeWeight(Ease ease, double t);  // t is clamped to 0..1
std::string easeName(Ease ease);         // "linear", "ease-in", "ease-out", "ease-in-out"
Ease parseEase(const std::string& name); // throws std::invalid_argument on an unknown name

// One key: the parameter reaches `value` at `frame`; `ease` shapes the segment that
// arrives at this key from the previous one.
struct TensionKey {
  int frame = 0;
  double value = 0.0;
  Ease ease = Ease::EaseInOut;
};

// One parameter's keys, kept sorted by frame with at most one key per frame. Before the
// first key the track holds the first value, after the last the last; an empty track is 0.
struct TensionTrack {
  std::vector<TensionKey> keys;

  void add(TensionKey key);                // inserts in order; replaces a key at the same frame
  double evaluate(double frame) const;     // any frame, fractional allowed
};

// Tracks by parameter name (jaw, orbicularis_oris, ...).
using TrackSet = std::map<std::string, TensionTrack>;

// Every parameter's value at one frame.
std::map<std::string, double> snapshot(const TrackSet& tracks, double frame);

// A phase of a parameter data file (thesis 6.3.2): from start_frame to finish_frame the
// parameter moves from the value it held at start_frame to `value`, then holds it.
struct Phase {
  int start_frame = 0;
  int finish_frame = 0;  // > start_frame
  double value = 0.0;
  Ease ease = Ease::EaseInOut;
};

// One parameter's phases, ordered and not overlapping; `initial` is held before the first.
struct PhaseTrack {
  double initial = 0.0;  // rest
  std::vector<Phase> phases;

  double evaluate(double frame) const;  // any frame, fractional allowed
};

// Phase tracks by parameter name: the contents of one or more parameter data files.
using PhaseSet = std::map<std::string, PhaseTrack>;

std::map<std::string, double> snapshot(const PhaseSet& phases, double frame);

// The same motion as keys, and back; both conversions keep every frame's value.
TensionTrack trackFromPhases(const PhaseTrack& phases);
PhaseTrack phasesFromTrack(const TensionTrack& track);

// Phase file text format, one or more parameters per file:
//   # comment; comments and blank lines are ignored
//   parameter jaw [initial VALUE]              (initial defaults to 0, the rest value)
//   START_FRAME FINISH_FRAME VALUE [EASE]      (EASE defaults to ease-in-out)
//   ...
//   parameter orbicularis_oris
//   ...
// Parsing validates (0 <= start < finish, phases in order without overlap, finite values,
// each parameter once) and throws std::runtime_error "name:line: problem".
PhaseSet parsePhases(const std::string& text, const std::string& name);
std::string formatPhases(const PhaseSet& phases);
PhaseSet readPhaseFile(const std::string& path);

}  // namespace phonoscope::speechmap
