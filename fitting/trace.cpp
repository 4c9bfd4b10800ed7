// Tracing the face through a video: detection, landmark fitting, tracking, loss checks.
#include "fitting/trace.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace phonoscope::fitting {

struct LandmarkModel::Impl {
  dlib::frontal_face_detector detector;
  dlib::shape_predictor predictor;
};

LandmarkModel::LandmarkModel(const std::string& path) : impl_(std::make_unique<Impl>()) {
  namespace fs = std::filesystem;
  if (!fs::exists(path))
    throw std::runtime_error(path + ": landmark model not found (Debian's libdlib-data provides " +
                             std::string(kDefaultLandmarkModel) + ")");
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": landmark model is not a file");
  try {
    dlib::deserialize(path) >> impl_->predictor;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a dlib shape predictor model (" +
                             std::string(e.what()).substr(0, 120) + ")");
  }
  if (impl_->predictor.num_parts() != 68)
    throw std::runtime_error(path + ": the model has " + std::to_string(impl_->predictor.num_parts()) +
                             " points, tracing needs dlib's 68-point layout");
  impl_->detector = dlib::get_frontal_face_detector();
}

LandmarkModel::~LandmarkModel() = default;

namespace {

using Points68 = std::array<Eigen::Vector2d, 68>;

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

// Follows one face from frame to frame. The detector's box is carried by the anchor
// (nose and eyes) of the last frame's points, so the predictor sees the kind of box it
// was trained on; a local detection around it confirms every frame that the face is
// still there, and a fresh detection on the whole frame runs only when it is not.
class FaceTracker {
 public:
  FaceTracker(const LandmarkModel& model, const TraceOptions& options)
      : predictor_(model.impl().predictor), detector_(model.impl().detector), options_(options) {}

  TracedFrame track(const cv::Mat& grey, int frame) {
    TracedFrame out;
    out.frame = frame;
    if (tracking_) {
      Box box = boxFromAnchor(last_anchor_);
      if (stillThere(grey, box)) {
        out.points = predict(grey, box);
        Anchor a = anchorOf(out.points);
        if (std::abs(a.scale / last_anchor_.scale - 1) < 0.2) {
          last_anchor_ = a;
          out.found = true;
          return out;
        }
      }
      tracking_ = false;
    }
    std::optional<Box> box = detect(grey);
    if (!box) return out;
    out.points = predict(grey, *box);
    out.found = out.detected = true;
    last_anchor_ = anchorOf(out.points);
    box_offset_ = (box->centre - last_anchor_.centre) / last_anchor_.scale;
    box_size_ = Eigen::Vector2d(box->width, box->height) / last_anchor_.scale;
    tracking_ = true;
    return out;
  }

 private:
  Box boxFromAnchor(const Anchor& a) const {
    return {a.centre + box_offset_ * a.scale, box_size_.x() * a.scale, box_size_.y() * a.scale};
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

  // A detection near the tracked box, on a crop around it scaled so the face is about
  // 100 px wide (the detector's window is 80): cheap, and it fails when the face is gone.
  bool stillThere(const cv::Mat& grey, const Box& box) {
    double scale = 100.0 / box.width;
    cv::Rect2d area(box.centre.x() - box.width, box.centre.y() - box.height, 2 * box.width, 2 * box.height);
    cv::Rect crop = cv::Rect(area) & cv::Rect(0, 0, grey.cols, grey.rows);
    if (crop.width < box.width / 2 || crop.height < box.height / 2) return false;
    cv::Mat patch;
    cv::resize(grey(crop), patch, cv::Size(), scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    std::vector<dlib::rectangle> faces = detector_(dlib::cv_image<unsigned char>(patch));
    Box local = box;
    local.centre -= Eigen::Vector2d(crop.x, crop.y);
    for (const dlib::rectangle& r : faces)
      if (overlap(boxOf(r, scale), local) > 0.3) return true;
    return false;
  }

  // The 68 points in the box, predicted on the face crop enlarged predict_upscale times
  // (bilinear), so the integer points of dlib are 1/upscale of a pixel apart.
  Points68 predict(const cv::Mat& grey, const Box& box) const {
    double u = std::max(1, options_.predict_upscale);
    cv::Rect2d area(box.centre.x() - 0.75 * box.width, box.centre.y() - 0.75 * box.height,
                    1.5 * box.width, 1.5 * box.height);
    cv::Rect crop = cv::Rect(area) & cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat patch;
    cv::resize(grey(crop), patch, cv::Size(), u, u, cv::INTER_LINEAR);
    // OpenCV's resize maps pixel centres: big = (small + 0.5) * u - 0.5.
    auto toPatch = [&](double x, double origin) { return (x - origin + 0.5) * u - 0.5; };
    dlib::rectangle rect(std::lround(toPatch(box.centre.x() - box.width / 2, crop.x)),
                         std::lround(toPatch(box.centre.y() - box.height / 2, crop.y)),
                         std::lround(toPatch(box.centre.x() + box.width / 2, crop.x)),
                         std::lround(toPatch(box.centre.y() + box.height / 2, crop.y)));
    dlib::full_object_detection shape = predictor_(dlib::cv_image<unsigned char>(patch), rect);
    Points68 points;
    for (int i = 0; i < 68; ++i)
      points[i] = {(shape.part(i).x() + 0.5) / u - 0.5 + crop.x, (shape.part(i).y() + 0.5) / u - 0.5 + crop.y};
    return points;
  }

  const dlib::shape_predictor& predictor_;
  dlib::frontal_face_detector detector_;  // a copy: detection uses scratch memory
  TraceOptions options_;
  bool tracking_ = false;
  Anchor last_anchor_;
  Eigen::Vector2d box_offset_{0, 0}, box_size_{0, 0};
};

void requireVideoFile(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw std::runtime_error(path + ": video not found");
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": video is not a file");
  if (fs::file_size(path) == 0) throw std::runtime_error(path + ": empty file (zero-length video)");
}

}  // namespace

Trace traceVideo(const std::string& path, const LandmarkModel& model, const TraceOptions& options,
                 const std::function<void(double)>& progress) {
  requireVideoFile(path);
  cv::VideoCapture video(path, cv::CAP_FFMPEG);
  if (!video.isOpened()) throw std::runtime_error(path + ": cannot be read as video (corrupt or unsupported)");
  Trace trace;
  trace.source = path;
  trace.fps = video.get(cv::CAP_PROP_FPS);
  if (!std::isfinite(trace.fps) || trace.fps <= 0) throw std::runtime_error(path + ": video has no frame rate");
  double expected_frames = video.get(cv::CAP_PROP_FRAME_COUNT);
  FaceTracker tracker(model, options);
  cv::Mat frame, grey;
  while (video.read(frame)) {
    if (frame.empty()) break;
    if (trace.frames.empty()) {
      trace.image_width = frame.cols;
      trace.image_height = frame.rows;
    }
    if (frame.channels() == 1) grey = frame;
    else cv::cvtColor(frame, grey, frame.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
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

std::vector<int> framesWithoutFace(const Trace& trace) {
  std::vector<int> out;
  for (const TracedFrame& f : trace.frames)
    if (!f.found) out.push_back(f.frame);
  return out;
}

std::vector<int> allFaceFrames(const Trace& trace) {
  std::vector<int> out;
  for (const TracedFrame& f : trace.frames)
    if (f.found) out.push_back(f.frame);
  return out;
}

std::string frameRanges(const std::vector<int>& frames) {
  std::ostringstream out;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    out << (i ? ", " : "") << frames[i];
    if (j > i) out << "-" << frames[j];
    i = j + 1;
  }
  return out.str();
}

namespace {

MouthKey keyOf(const TracedFrame& f, double fps) {
  std::map<int, Eigen::Vector2d> points;
  for (int i = 0; i < 68; ++i) points[i] = f.points[i];
  return keyFromDlib68(f.frame, f.frame / fps, points);
}

}  // namespace

std::vector<double> innerOpenings(const Trace& trace) {
  std::vector<double> out;
  for (const TracedFrame& f : trace.frames)
    out.push_back(f.found ? innerOpening(keyOf(f, trace.fps)).value() : std::numeric_limits<double>::quiet_NaN());
  return out;
}

KeySet keysFromTrace(const Trace& trace, const std::vector<int>& frames) {
  KeySet set;
  set.fps = trace.fps;
  set.image_width = trace.image_width;
  set.image_height = trace.image_height;
  set.units = "px";
  set.source = trace.source;
  for (int n : frames)
    if (n >= 0 && n < int(trace.frames.size()) && trace.frames[n].found)
      set.keys.push_back(keyOf(trace.frames[n], trace.fps));
  return set;
}

}  // namespace phonoscope::fitting
