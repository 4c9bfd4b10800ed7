// 2D images: the 8-bit RGB image every frame, still, plot and contact sheet is, PNG files
// (libpng), and what is drawn on them: text set in DejaVu Sans (FreeType; captions and
// labels), anti-aliased lines and dots (plots, traced points), and resampled regions
// (zoomed crops). Coordinates are pixels, x right, y down, (0, 0) the top left corner of
// the top left pixel; a pixel's centre is at (x + 0.5, y + 0.5).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace phonoscope::image {

using Rgb = std::array<std::uint8_t, 3>;

// 8-bit RGB, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h, Rgb fill = {0, 0, 0});
  const std::uint8_t* pixel(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
  std::uint8_t* pixel(int x, int y) { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

// The largest image Phonoscope makes or reads: 16384 pixels a side, 2^28 pixels in all.
inline constexpr int kMaxSide = 16384;
inline constexpr long long kMaxPixels = 1LL << 28;

// PNG files; errors throw "path: problem". Reading refuses images past the limits above
// before allocating, and turns grey, palette and 16-bit images into 8-bit RGB.
void writePng(const Image& image, const std::string& path);
Image readPng(const std::string& path);

// Texture files in memory (a head's base colour image, face/mesh.h), PNG or JPEG, through
// stb_image. textureFileMime tells the format by the file's signature ("image/png",
// "image/jpeg", or "" for anything else); textureFileSize reads the size from the header
// alone; decodeTextureFile decodes to 8-bit RGB (alpha dropped, grey expanded). Both throw
// "what: problem" for another format, an unreadable file, a file over kMaxTextureFileBytes
// or an image over kMaxTextureSide a side, refused before the pixels are allocated.
inline constexpr int kMaxTextureSide = 8192;
inline constexpr std::size_t kMaxTextureFileBytes = std::size_t(64) << 20;
struct TextureSize {
  int width = 0, height = 0;
};
std::string textureFileMime(const std::string& file);
TextureSize textureFileSize(const std::string& file, const std::string& what);
Image decodeTextureFile(const std::string& file, const std::string& what);

// Blends `colour` into pixel (x, y) by `coverage` in 0..1 (outside the image: nothing).
void blend(Image& image, int x, int y, const Rgb& colour, double coverage);

// A line of width `width` from (x0, y0) to (x1, y1), round-capped, anti-aliased.
void drawLine(Image& image, double x0, double y0, double x1, double y1, const Rgb& colour, double width = 1);
// A filled disc of radius r about (x, y), anti-aliased.
void drawDot(Image& image, double x, double y, double r, const Rgb& colour);

// A line of text (UTF-8) set once in DejaVu Sans at `pixel_height` (the em size), with an
// outline `outline` pixels wide around the glyphs (0: none), and drawn any number of
// times: its coverage bitmaps (glyphs, outline), width and height in pixels (the outline
// included), and the baseline's row. Throws for a font that cannot be loaded (Debian's
// fonts-dejavu-core installs it) and for text that is not UTF-8 or over 1,000 characters.
class TextLine {
 public:
  TextLine(const std::string& utf8, int pixel_height, int outline = 0);
  int width() const { return width_; }
  int height() const { return height_; }
  int baseline() const { return baseline_; }
  double coverage(int x, int y) const { return glyphs_[std::size_t(y) * width_ + x] / 255.0; }
  double outlineCoverage(int x, int y) const { return outline_[std::size_t(y) * width_ + x] / 255.0; }

 private:
  int width_ = 0, height_ = 0, baseline_ = 0;
  std::vector<std::uint8_t> glyphs_, outline_;
};

inline constexpr std::size_t kMaxTextCharacters = 1000;

// TextLine's checks of its text, for text given before the work: throws "what: not UTF-8
// text" or "what: more than 1000 characters, the limit of a caption or label".
void requireTextLine(const std::string& utf8, const std::string& what);

// Draws `text` with its top left corner at (x, y): the outline in `outline_colour`, the
// glyphs over it in `colour`.
void drawText(Image& image, const TextLine& text, int x, int y, const Rgb& colour,
              const Rgb& outline_colour = {20, 20, 20});

// The caption of a frame: white text with a dark outline, centred at the bottom, about
// 1/18 of the image high and shrunk to fit 94 % of its width. Set once, drawn per frame.
class Caption {
 public:
  Caption(const std::string& text, int image_width, int image_height);
  void draw(Image& image) const;

 private:
  std::unique_ptr<TextLine> line_;  // empty for no text or a tiny image
  int x_ = 0, y_ = 0;
};

// The region of `source` that the affine map p_source = origin + p * scale carries onto
// a new image of width x height pixels (p a pixel of the new image), sampled bilinearly;
// outside the source, `background`.
Image resampled(const Image& source, int width, int height, double origin_x, double origin_y, double scale,
                const Rgb& background = {0, 0, 0});

// Copies `part` into `image` with its top left corner at (x, y), clipped to the image.
void paste(Image& image, const Image& part, int x, int y);

}  // namespace phonoscope::image
