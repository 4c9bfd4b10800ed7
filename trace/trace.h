// Tracing mouth keys from video of the actor (thesis 5.6.3, 5.7, traced by hand there):
// dlib's frontal face detector finds the face, dlib's 68-point shape predictor fits the
// landmarks, tracking reuses the last frame's face box and detects afresh only when the
// face is lost; the points are stabilised in time; keys are chosen every frame, every N
// frames, or at the sound track's accents plus the mouth-opening extremes between them
// (the exposure-sheet practice, about one key every four or five frames); a contact sheet of the
// key mouths lets the animator review them.
#pragma once

#include "keys/keys.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace phonoscope::image {
struct Image;
}

namespace phonoscope::trace {

// Debian's libdlib-data installs the 68-point model here.
inline constexpr const char* kDefaultLandmarkModel =
    "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

namespace detail {
struct Landmarks;  // the tracker module's (trace/detail/tracker_module.h)
}

// The face detector and the 68-point shape predictor. Loading takes about a second:
// load once per process and share. Throws "path: problem" for a missing or bad model.
class LandmarkModel {
 public:
  explicit LandmarkModel(const std::string& path = kDefaultLandmarkModel);
  ~LandmarkModel();
  LandmarkModel(const LandmarkModel&) = delete;
  LandmarkModel& operator=(const LandmarkModel&) = delete;
  const detail::Landmarks& landmarks() const { return *impl_; }

 private:
  detail::Landmarks* impl_;
};

// Edge-preserving temporal smoothing (a bilateral filter in time): each point becomes the
// average of itself over neighbouring frames, weighted by a Gaussian in frame distance
// and a Gaussian in its displacement. Jitter (small displacements) is averaged away;
// a fast closure (a displacement many range_sigma wide) keeps its frame, with no lag,
// since the window is centred.
struct StabiliserOptions {
  int radius = 3;              // frames either side
  double time_sigma = 2.0;     // frames
  double range_sigma = 0.015;  // fraction of the eye distance (about 0.7 px on GRID)
};

struct TraceOptions {
  int detect_max_width = 640;       // the detector runs on the grey frame scaled to at most this width
  double min_face_px = 60;          // faces smaller than this (box width in the frame) are ignored
  double box_follow = 0.1;          // per frame, how far the predictor's box follows the detector's
  int predict_upscale = 3;          // the predictor sees the face crop enlarged so (sub-pixel points)
  int predict_samples = 4;          // predictions averaged per frame: the face and its mirror image,
                                    // with the face box nudged (1..12)
  bool stabilise = true;
  StabiliserOptions stabiliser;
};

// One video frame's face: the 68 dlib points in image pixels (x right, y down).
struct TracedFrame {
  int frame = 0;
  bool found = false;     // false: no face on this frame (skipped, never invented)
  bool detected = false;  // the face was found by a fresh detection, not tracked
  std::array<Eigen::Vector2d, 68> points{};
};

struct Trace {
  std::string source;                 // the video path
  double fps = 0;
  int image_width = 0, image_height = 0;
  std::vector<TracedFrame> frames;    // every frame of the video, in order
};

// Reads every frame of a video that OpenCV/ffmpeg reads and traces the face. Throws
// "path: problem" for a missing, unreadable or empty video, or one with no face on any
// frame. progress (if given) receives the fraction done.
// The video's frame rate (its container's). Throws "path: problem" as traceVideo does.
double videoFrameRate(const std::string& path);

Trace traceVideo(const std::string& path, const LandmarkModel& model, const TraceOptions& options = {},
                 const std::function<void(double)>& progress = {});

// The largest face in one still image (a photograph, a render of a head): the detector on
// the whole image, then the 68-point predictor as traceVideo runs it on a frame (mirrored
// and nudged predictions averaged). `frame` is 0; `found` is false when there is no face.
TracedFrame traceImage(const image::Image& image, const LandmarkModel& model, const TraceOptions& options = {});

// Smooths the points of consecutive found frames (never across a frame without a face).
void stabilise(std::vector<TracedFrame>& frames, const StabiliserOptions& options = {});

// The same filter on one coordinate track (for tests): scale is the length range_sigma
// is a fraction of.
std::vector<double> stabiliseTrack(const std::vector<double>& track, double scale,
                                   const StabiliserOptions& options = {});

// Frame numbers without a face, and them as text ("12-15, 40").
std::vector<int> framesWithoutFace(const Trace& trace);
std::string frameRanges(const std::vector<int>& frames);

// The inner-lip opening of every frame (innerOpening of its key, pixels); NaN where no face.
std::vector<double> innerOpenings(const Trace& trace);
// The traced frames as keys (dlib 68 importer); frames without a face are left out.
keys::KeySet keysFromTrace(const Trace& trace, const std::vector<int>& frames);
// Every frame number with a face.
std::vector<int> allFaceFrames(const Trace& trace);

// ---- Key selection (trace_select.cpp) ----
struct KeySelectionOptions {
  int min_gap = 2;              // no two keys closer than this (frames; 2 keeps two-frame closures)
  int max_gap = 8;              // a gap longer than this gets a key where interpolation errs most
  double extreme_prominence = 0.1;  // an opening extreme counts when it stands out by this
                                    // fraction of the clip's opening range from both sides
};

// Every n-th frame with a face (counting from the first), plus the last one.
std::vector<int> keysEvery(const std::vector<double>& opening, int n);

// Keys at the accents and at the mouth-opening extremes between them (opening per frame,
// NaN for no face; accents as frame numbers). The first and last face frames are keys;
// keys never fall on frames without a face; spacing is held within min_gap..max_gap where
// the face frames allow.
std::vector<int> keysAtAccents(const std::vector<int>& accent_frames, const std::vector<double>& opening,
                               const KeySelectionOptions& options = {});

// The accents of a video's own sound track, as frame numbers at the video's frame rate (the
// audio library's readSoundTrack and analyse). Throws "path: problem" when the video has no
// sound track.
std::vector<int> videoAccentFrames(const std::string& video);

// ---- Review contact sheet (review.cpp) ----
struct ReviewOptions {
  int columns = 8;
  int cell_width = 160;     // pixels per mouth
};

// Writes a PNG contact sheet: each key's mouth from the video with its points drawn
// (outer lip, inner lip) and its frame number, in key order. Reads the video again.
void writeReviewSheet(const std::string& video, const keys::KeySet& keys, const std::string& png_path,
                      const ReviewOptions& options = {});

}  // namespace phonoscope::trace
