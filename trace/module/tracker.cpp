// The tracker's module (common/module.h): dlib's face detector and 68-point shape
// predictor following one face through a video, frame by frame. The models load from their
// cache in milliseconds (trace/module/landmark_model.h).
#include "trace/detail/tracker_module.h"

#include "common/module.h"

#include "image/image.h"
#include "image/video.h"
#include "trace/module/landmark_model.h"

#include <dlib/opencv.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace phonoscope::trace::detail {

// The detector and the predictor, shared by every load of the same model (sharedModel).
struct Landmarks {
  std::shared_ptr<const LoadedLandmarkModel> model;
};

namespace {

// The model of `path` through its cache (cacheDir()). One copy per file and cache folder
// while any Landmarks holds it: loading it again (tests, benchmarks) costs a stat, and a
// model without a cache is not parsed and held twice. Thread-safe.
std::shared_ptr<const LoadedLandmarkModel> sharedModel(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const LoadedLandmarkModel>> loaded;
  const std::string cache_dir = cacheDir();
  const FileStamp stamp = statFile(path);
  const std::string key =
      path + '\n' + cache_dir + '\n' + std::to_string(stamp.size) + ' ' + std::to_string(stamp.mtime_ns);
  std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const LoadedLandmarkModel> model = loaded[key].lock();
  if (!model) {
    model = std::make_shared<const LoadedLandmarkModel>(loadLandmarkModel(path, cache_dir));
    loaded[key] = model;
  }
  return model;
}

Landmarks* loadLandmarks(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path))
    throw std::runtime_error(path + ": landmark model not found (Debian's libdlib-data provides " +
                             std::string(kDefaultLandmarkModel) + ")");
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": landmark model is not a file");
  if (!std::ifstream(path)) throw std::runtime_error(path + ": landmark model cannot be read");
  std::shared_ptr<const LoadedLandmarkModel> model;
  try {
    model = sharedModel(path);
  } catch (const std::exception& e) {  // "path: problem"; dlib's may run over lines: its first, cut short
    std::string problem = e.what();
    if (problem.rfind(path + ": ", 0) == 0) problem.erase(0, path.size() + 2);
    throw std::runtime_error(path + ": not a dlib shape predictor model (" +
                             problem.substr(0, std::min<std::size_t>(problem.find('\n'), 120)) + ")");
  }
  if (model->predictor.num_parts() != 68)
    throw std::runtime_error(path + ": the model has " + std::to_string(model->predictor.num_parts()) +
                             " points, tracing needs dlib's 68-point layout");
  return new Landmarks{std::move(model)};
}

void freeLandmarks(Landmarks* landmarks) { delete landmarks; }

using Points68 = std::array<Eigen::Vector2d, 68>;

// dlib point i of a face is point kMirror68[i] of its mirror image.
constexpr std::array<int, 68> kMirror68 = {
    16, 15, 14, 13, 12, 11, 10, 9,  8,  7,  6,  5,  4,  3,  2,  1,  0,   // jaw line
    26, 25, 24, 23, 22, 21, 20, 19, 18, 17,                              // brows
    27, 28, 29, 30, 35, 34, 33, 32, 31,                                  // nose
    45, 44, 43, 42, 47, 46, 39, 38, 37, 36, 41, 40,                      // eyes
    54, 53, 52, 51, 50, 49, 48, 59, 58, 57, 56, 55,                      // outer lip
    64, 63, 62, 61, 60, 67, 66, 65};                                     // inner lip

// Where the face is, from the points that do not move with speech (nose, eyes 27-47):
// their centroid and RMS spread. Mouth and jaw movement leave it unchanged.
struct Anchor {
  Eigen::Vector2d centre{0, 0};
  double scale = 0;
};

Anchor anchorOf(const Points68& p) {
  Anchor a;
  for (int i = 27; i <= 47; ++i) a.centre += p[i];
  a.centre /= 21.0;
  for (int i = 27; i <= 47; ++i) a.scale += (p[i] - a.centre).squaredNorm();
  a.scale = std::sqrt(a.scale / 21.0);
  return a;
}

struct Box {
  Eigen::Vector2d centre{0, 0};
  double width = 0, height = 0;
};

double overlap(const Box& a, const Box& b) {  // intersection over union
  double ix = std::max(0.0, std::min(a.centre.x() + a.width / 2, b.centre.x() + b.width / 2) -
                                std::max(a.centre.x() - a.width / 2, b.centre.x() - b.width / 2));
  double iy = std::max(0.0, std::min(a.centre.y() + a.height / 2, b.centre.y() + b.height / 2) -
                                std::max(a.centre.y() - a.height / 2, b.centre.y() - b.height / 2));
  double inter = ix * iy;
  return inter / (a.width * a.height + b.width * b.height - inter);
}

Box boxOf(const dlib::rectangle& r, double scale) {
  return {{(r.left() + r.right()) / 2.0 / scale, (r.top() + r.bottom()) / 2.0 / scale},
          r.width() / scale, r.height() / scale};
}

// Follows one face from frame to frame. The predictor's face box rides on the last
// frame's anchor (nose and eyes), which is steady, so the points do not inherit the
// detector's box jitter; its place relative to the anchor is learnt from the detector
// and follows the detector's boxes slowly (box_follow per frame). The detector runs every
// frame on a small crop around the face to confirm it is still there, and on the whole
// frame only when it is not (the first frame, or tracking lost).
class FaceTracker {
 public:
  FaceTracker(const Landmarks& model, const TraceOptions& options)
      : predictor_(model.model->predictor), detector_(model.model->detector), options_(options) {}

  TracedFrame track(const cv::Mat& grey, int frame) {
    TracedFrame out;
    out.frame = frame;
    std::optional<Box> seen;
    if (anchor_) seen = detectNear(grey, boxFromAnchor(*anchor_));
    if (seen) {
      learnBox(*seen, *anchor_, options_.box_follow);
    } else {
      anchor_.reset();
      seen = detect(grey);
      if (!seen) return out;
      out.detected = true;
    }
    Box box = anchor_ ? boxFromAnchor(*anchor_) : *seen;
    out.points = predict(grey, box);
    out.found = true;
    bool fresh = !anchor_;
    anchor_ = anchorOf(out.points);
    if (fresh) learnBox(*seen, *anchor_, 1.0);
    return out;
  }

 private:
  Box boxFromAnchor(const Anchor& a) const {
    return {a.centre + box_offset_ * a.scale, box_size_.x() * a.scale, box_size_.y() * a.scale};
  }

  // Moves the box's place relative to the anchor the fraction `rate` toward `box`.
  void learnBox(const Box& box, const Anchor& a, double rate) {
    box_offset_ += rate * ((box.centre - a.centre) / a.scale - box_offset_);
    box_size_ += rate * (Eigen::Vector2d(box.width, box.height) / a.scale - box_size_);
  }

  // The largest face on the whole frame (scaled down for speed), if any.
  std::optional<Box> detect(const cv::Mat& grey) {
    double scale = std::min(1.0, double(options_.detect_max_width) / grey.cols);
    cv::Mat small = grey;
    if (scale < 1) cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
    std::vector<dlib::rectangle> faces = detector_(dlib::cv_image<unsigned char>(small));
    std::optional<Box> best;
    for (const dlib::rectangle& r : faces) {
      Box b = boxOf(r, scale);
      if (b.width >= options_.min_face_px && (!best || b.width > best->width)) best = b;
    }
    return best;
  }

  // The face near a box: a detection on a crop around it, scaled so the face is about
  // 100 px wide (the detector's window is 80). Cheap; none when the face is gone.
  std::optional<Box> detectNear(const cv::Mat& grey, const Box& last) {
    double scale = 100.0 / last.width;
    cv::Rect2d area(last.centre.x() - 0.8 * last.width, last.centre.y() - 0.8 * last.height, 1.6 * last.width,
                    1.6 * last.height);
    cv::Rect crop = cv::Rect(area) & cv::Rect(0, 0, grey.cols, grey.rows);
    if (crop.width < last.width / 2 || crop.height < last.height / 2) return std::nullopt;
    cv::Mat patch;
    cv::resize(grey(crop), patch, cv::Size(), scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    std::optional<Box> best;
    double best_overlap = 0.3;
    for (const dlib::rectangle& r : detector_(dlib::cv_image<unsigned char>(patch))) {
      Box b = boxOf(r, scale);
      b.centre += Eigen::Vector2d(crop.x, crop.y);
      if (double o = overlap(b, last); o > best_overlap) best_overlap = o, best = b;
    }
    return best;
  }

  // The 68 points in the box: the mean of the predictions on the face crop and on its
  // mirror image, each with the box nudged a little (options.predict_samples in all).
  // Averaging cancels much of the predictor's sensitivity to the exact box, which is what
  // makes its inner-lip points jitter. The crop is enlarged predict_upscale times
  // (bilinear), so dlib's integer points are 1/upscale of a pixel apart.
  Points68 predict(const cv::Mat& grey, const Box& box) const {
    double u = std::max(1, options_.predict_upscale);
    cv::Rect2d area(box.centre.x() - 0.8 * box.width, box.centre.y() - 0.8 * box.height,
                    1.6 * box.width, 1.6 * box.height);
    cv::Rect crop = cv::Rect(area) & cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat patch, mirrored;
    cv::resize(grey(crop), patch, cv::Size(), u, u, cv::INTER_LINEAR);
    cv::flip(patch, mirrored, 1);
    // OpenCV's resize maps pixel centres: big = (small + 0.5) * u - 0.5.
    auto toPatch = [&](double x, double origin) { return (x - origin + 0.5) * u - 0.5; };
    auto fromPatch = [&](double x, double origin) { return (x + 0.5) / u - 0.5 + origin; };
    static const std::array<std::array<double, 3>, 6> nudges = {{  // dx, dy (box widths), scale
        {0, 0, 1}, {0.03, 0.02, 1.03}, {-0.03, -0.02, 0.97}, {0.03, -0.02, 0.97}, {-0.03, 0.02, 1.03}, {0, 0, 1.05}}};
    const int samples = std::clamp(options_.predict_samples, 1, 2 * int(nudges.size()));
    // Samples [first, last) summed; the second half runs on another core when there is one.
    auto predictSamples = [&](int first, int last) {
      Points68 sum;
      sum.fill(Eigen::Vector2d::Zero());
      for (int s = first; s < last; ++s) {
        bool mirror = s % 2 == 1;
        const auto& [dx, dy, k] = nudges[s / 2];
        double cx = toPatch(box.centre.x() + dx * box.width, crop.x);
        double cy = toPatch(box.centre.y() + dy * box.height, crop.y);
        double hw = k * box.width * u / 2, hh = k * box.height * u / 2;
        if (mirror) cx = patch.cols - 1 - cx;
        dlib::rectangle rect(std::lround(cx - hw), std::lround(cy - hh), std::lround(cx + hw), std::lround(cy + hh));
        dlib::full_object_detection shape = predictor_(dlib::cv_image<unsigned char>(mirror ? mirrored : patch), rect);
        for (int i = 0; i < 68; ++i) {
          double x = shape.part(i).x(), y = shape.part(i).y();
          if (mirror) x = patch.cols - 1 - x;
          sum[mirror ? kMirror68[i] : i] += Eigen::Vector2d(fromPatch(x, crop.x), fromPatch(y, crop.y));
        }
      }
      return sum;
    };
    const int half = std::thread::hardware_concurrency() > 1 ? samples / 2 : 0;
    std::future<Points68> second = std::async(half > 0 ? std::launch::async : std::launch::deferred,
                                              predictSamples, half, samples);
    Points68 sum = predictSamples(0, half);
    Points68 rest = second.get();
    for (int i = 0; i < 68; ++i) sum[i] += rest[i];
    for (Eigen::Vector2d& p : sum) p /= samples;
    return sum;
  }

  const MappedShapePredictor& predictor_;
  dlib::frontal_face_detector detector_;  // a copy: detection uses scratch memory
  TraceOptions options_;
  std::optional<Anchor> anchor_;          // the last frame's, while tracking
  Eigen::Vector2d box_offset_{0, 0}, box_size_{0, 0};  // the box relative to the anchor
};

Trace traceFrames(const std::string& path, const Landmarks& model, const TraceOptions& options,
                  const std::function<void(double)>& progress, image::VideoProber probe) {
  image::VideoReader video(path, {}, probe);
  Trace trace;
  trace.source = path;
  trace.fps = video.info().fps;
  trace.image_width = video.width(), trace.image_height = video.height();
  const double expected_frames = video.info().frame_count;
  FaceTracker tracker(model, options);
  std::vector<std::uint8_t> rgb;
  cv::Mat grey;
  while (video.next(rgb)) {
    // Grey as OpenCV weighs it (0.299 R + 0.587 G + 0.114 B), the tracker's input.
    cv::cvtColor(cv::Mat(video.height(), video.width(), CV_8UC3, rgb.data()), grey, cv::COLOR_RGB2GRAY);
    trace.frames.push_back(tracker.track(grey, int(trace.frames.size())));
    if (progress && expected_frames > 0) progress(std::min(1.0, trace.frames.size() / expected_frames));
  }
  if (trace.frames.empty()) throw std::runtime_error(path + ": video has no frames (corrupt or empty)");
  if (framesWithoutFace(trace).size() == trace.frames.size())
    throw std::runtime_error(path + ": no face found on any of its " + std::to_string(trace.frames.size()) +
                             " frames");
  if (options.stabilise) stabilise(trace.frames, options.stabiliser);
  return trace;
}

TracedFrame traceStill(const image::Image& image, const Landmarks& model, const TraceOptions& options) {
  cv::Mat grey;
  cv::cvtColor(cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data())), grey,
               cv::COLOR_RGB2GRAY);
  return FaceTracker(model, options).track(grey, 0);
}

const TrackerModule kModule{loadLandmarks, freeLandmarks, traceFrames, traceStill};

}  // namespace
}  // namespace phonoscope::trace::detail

PHONOSCOPE_MODULE(trace, phonoscope::trace::detail::kModule)
