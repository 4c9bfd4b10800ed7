// Images on disk (PNG through OpenCV), burned-in captions, stills.
#include "render/render.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace phonoscope::render {
namespace {

// A view of the image's pixels as an OpenCV matrix (RGB order, not copied).
cv::Mat asMat(Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, image.rgb.data());
}

}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw std::runtime_error(path + ": empty or inconsistent image");
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write PNG (" + e.msg + ")");
  }
  if (!ok) throw std::runtime_error(path + ": cannot write PNG");
}

Image readPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": image not found");
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path + ": not an image OpenCV reads");
  Image image;
  image.width = bgr.cols, image.height = bgr.rows;
  image.rgb.resize(std::size_t(bgr.cols) * bgr.rows * 3);
  cv::cvtColor(bgr, asMat(image), cv::COLOR_BGR2RGB);
  return image;
}

void drawCaption(Image& image, const std::string& text) {
  if (text.empty() || image.width < 8 || image.height < 8) return;
  cv::Mat mat = asMat(image);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // Text height about 1/18 of the image, shrunk until it fits the width.
  double scale = image.height / 18.0 / 22.0;
  int thickness = std::max(1, int(image.height / 240.0 + 0.5));
  int baseline = 0;
  cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  if (size.width > image.width * 0.94) {
    scale *= image.width * 0.94 / size.width;
    size = cv::getTextSize(text, font, scale, thickness, &baseline);
  }
  cv::Point origin((image.width - size.width) / 2, image.height - baseline - image.height / 30);
  cv::putText(mat, text, origin, font, scale, cv::Scalar(20, 20, 20), thickness + 2 * std::max(1, thickness / 2 + 1),
              cv::LINE_AA);
  cv::putText(mat, text, origin, font, scale, cv::Scalar(255, 255, 255), thickness, cv::LINE_AA);
}

void renderStill(const face::TriangleMesh& mesh, const RenderOptions& options,
                 const std::string& png_path, const std::string& caption) {
  RenderOptions one = options;
  one.threads = 1;  // a single frame: one context is enough
  Image image = Renderer(one).render(mesh);
  drawCaption(image, caption);
  writePng(image, png_path);
}

}  // namespace phonoscope::render
