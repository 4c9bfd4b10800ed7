// Text on images: DejaVu Sans (Debian's fonts-dejavu-core) rasterised by FreeType into a
// coverage bitmap, with kerning; drawn with an optional outline (a dilation of the
// coverage) for legibility over any picture.
#include "image/image.h"

#include "common/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace phonoscope::image {
namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The code points of UTF-8 text (checked beforehand).
std::vector<char32_t> codePoints(const std::string& utf8) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < utf8.size();) {
    const unsigned char c = utf8[i];
    const int extra = c < 0x80 ? 0 : c < 0xe0 ? 1 : c < 0xf0 ? 2 : 3;
    char32_t code = extra == 0 ? c : c & (0x3f >> extra);
    for (int k = 1; k <= extra; ++k) code = (code << 6) | (utf8[i + k] & 0x3f);
    out.push_back(code);
    i += extra + 1;
  }
  return out;
}

// One FreeType library and face for the process, used under a lock.
struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex mutex;
  Font() {
    if (FT_Init_FreeType(&library) != 0 || FT_New_Face(library, kFont, 0, &face) != 0)
      throw std::runtime_error(std::string(kFont) + ": font not found (Debian's fonts-dejavu-core installs it)");
  }
};

Font& font() {
  static Font* f = new Font;  // kept for the process's life
  return *f;
}

struct Glyph {
  int left = 0, top = 0, width = 0, rows = 0;
  std::vector<std::uint8_t> coverage;
};

// The glyphs of `utf8` at the face's current size, placed along the baseline.
std::vector<Glyph> setGlyphs(FT_Face face, const std::string& utf8, long& pen) {
  std::vector<Glyph> glyphs;
  pen = 0;  // 26.6 fixed point
  FT_UInt previous = 0;
  for (char32_t code : codePoints(utf8)) {
    const FT_UInt index = FT_Get_Char_Index(face, code);
    if (previous && index && FT_HAS_KERNING(face)) {
      FT_Vector kern;
      FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &kern);
      pen += kern.x;
    }
    if (FT_Load_Glyph(face, index, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    Glyph glyph{int(pen >> 6) + g->bitmap_left, g->bitmap_top, int(g->bitmap.width), int(g->bitmap.rows), {}};
    for (int r = 0; r < glyph.rows; ++r)
      glyph.coverage.insert(glyph.coverage.end(), g->bitmap.buffer + r * g->bitmap.pitch,
                            g->bitmap.buffer + r * g->bitmap.pitch + glyph.width);
    glyphs.push_back(std::move(glyph));
    pen += g->advance.x;
    previous = index;
  }
  return glyphs;
}

// The outline: the strongest glyph coverage within `r` pixels of each pixel.
std::vector<std::uint8_t> dilated(const std::vector<std::uint8_t>& coverage, int width, int height, int r) {
  std::vector<std::uint8_t> out(coverage.size(), 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t near = 0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int sx = x + dx, sy = y + dy;
          if (dx * dx + dy * dy > r * r || sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
          near = std::max(near, coverage[std::size_t(sy) * width + sx]);
        }
      out[std::size_t(y) * width + x] = near;
    }
  return out;
}

}  // namespace

void requireTextLine(const std::string& utf8, const std::string& what) {
  common::requireUtf8(utf8, what);
  if (utf8.size() > kMaxTextCharacters && codePoints(utf8).size() > kMaxTextCharacters)
    throw std::runtime_error(what + ": more than " + std::to_string(kMaxTextCharacters) +
                             " characters, the limit of a caption or label");
}

TextLine::TextLine(const std::string& utf8, int pixel_height, int outline) {
  requireTextLine(utf8, "text");
  outline = std::clamp(outline, 0, 32);
  Font& f = font();
  std::lock_guard<std::mutex> lock(f.mutex);
  FT_Set_Pixel_Sizes(f.face, 0, FT_UInt(std::clamp(pixel_height, 4, 512)));
  long pen = 0;
  const std::vector<Glyph> glyphs = setGlyphs(f.face, utf8, pen);
  const int ascent = int(f.face->size->metrics.ascender >> 6), descent = int(-f.face->size->metrics.descender >> 6);
  width_ = std::max(1, int(pen >> 6) + 1) + 2 * outline;
  height_ = ascent + descent + 2 * outline;
  baseline_ = ascent + outline;
  glyphs_.assign(std::size_t(width_) * height_, 0);
  for (const Glyph& g : glyphs)
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c) {
        const int x = outline + g.left + c, y = baseline_ - g.top + r;
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        std::uint8_t& cell = glyphs_[std::size_t(y) * width_ + x];
        cell = std::max(cell, g.coverage[std::size_t(r) * g.width + c]);
      }
  outline_ = outline > 0 ? dilated(glyphs_, width_, height_, outline) : std::vector<std::uint8_t>(glyphs_.size(), 0);
}

void drawText(Image& image, const TextLine& text, int x, int y, const Rgb& colour, const Rgb& outline_colour) {
  for (int ty = 0; ty < text.height(); ++ty)
    for (int tx = 0; tx < text.width(); ++tx) {
      blend(image, x + tx, y + ty, outline_colour, text.outlineCoverage(tx, ty));
      blend(image, x + tx, y + ty, colour, text.coverage(tx, ty));
    }
}

Caption::Caption(const std::string& text, int image_width, int image_height) {
  if (text.empty() || image_width < 8 || image_height < 8) return;
  int size = std::max(6, image_height / 18);
  line_ = std::make_unique<TextLine>(text, size, std::max(1, size / 12));
  if (line_->width() > image_width * 0.94) {
    size = std::max(4, int(size * image_width * 0.94 / line_->width()));
    line_ = std::make_unique<TextLine>(text, size, std::max(1, size / 12));
  }
  x_ = (image_width - line_->width()) / 2;
  y_ = image_height - image_height / 30 - line_->height();
}

void Caption::draw(Image& image) const {
  if (line_) drawText(image, *line_, x_, y_, {255, 255, 255});
}

}  // namespace phonoscope::image
