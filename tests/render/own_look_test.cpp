// A head's own look drawn: surface materials with textures (sampled at the corner UVs,
// sRGB-decoded) and vertex colours, against the renderer's own lighting measured on white
// and black quads; the vertices split at UV seams; switching between looks.
#include "render/detail/own_look.h"
#include "render/render.h"
#include "test_meshes.h"

#include "image/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

namespace phonoscope::render {
namespace {

using face::Material;

RenderOptions small() {
  RenderOptions o;
  o.width = 160, o.height = 120;
  return o;
}

const glm::vec3 kCentre{0, 55, 0};
constexpr float kHalf = 50;

// The square of test_meshes.h with UVs: its image's top left at the square's top left
// (face/mesh.h's UVs: v down the image).
face::TriangleMesh texturedSquare() {
  face::TriangleMesh q = test::square(kCentre, kHalf, 0, Material::Skin);
  const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // the corners (-1,-1), (1,-1), (1,1), (-1,1)
  for (const glm::uvec3& t : q.triangles)
    for (int c = 0; c < 3; ++c) q.corner_uvs.push_back(uv[t[c]]);
  return q;
}

// A PNG file's bytes: 4x4 pixels, each 2x2 quadrant one colour (top left, top right,
// bottom left, bottom right).
std::string quadrantsPng(const std::array<image::Rgb, 4>& colours) {
  image::Image im(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const image::Rgb& c = colours[(y / 2) * 2 + x / 2];
      std::copy(c.begin(), c.end(), im.pixel(x, y));
    }
  const std::string path = (std::filesystem::temp_directory_path() / ("own_look_" + std::to_string(::getpid()) + ".png")).string();
  image::writePng(im, path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  return bytes;
}

// The square drawn in one vertex colour (linear), weight 1.
Image colouredSquare(float linear) {
  face::TriangleMesh q = test::square(kCentre, kHalf, 0, Material::Skin);
  q.vertex_colours.assign(4, glm::vec4(linear, linear, linear, 1));
  return Renderer(small()).render(q);
}

// The display value of linear albedo a at pixel p, channel c, measured off the squares of
// albedo kReference and 0: the flat square is lit alike everywhere, display =
// sqrt(min(a L + S, 1)), so L = (R^2 - B^2) / kReference and S = B^2. The reference is dim
// enough not to saturate.
constexpr float kReference = 0.25f;
double litDisplay(float a, glm::ivec2 p, int c) {
  static const Image reference = colouredSquare(kReference), black = colouredSquare(0);
  const double r = reference.pixel(p.x, p.y)[c] / 255.0, b = black.pixel(p.x, p.y)[c] / 255.0;
  EXPECT_LT(reference.pixel(p.x, p.y)[c], 250);
  return 255 * std::sqrt(std::min(1.0, a * (r * r - b * b) / kReference + b * b));
}

glm::ivec2 pixelAt(const RenderOptions& o, glm::vec2 face_mm) {
  const glm::vec2 p = projectToImage(viewCameras(o)[0], {face_mm.x, face_mm.y, 0});
  return glm::ivec2(std::floor(p.x), std::floor(p.y));
}

TEST(OwnLook, TexturedSquareShowsEachQuadrantsColourLitAsAPlainSquareIs) {
  face::TriangleMesh q = texturedSquare();
  face::SurfaceMaterial s;
  s.name = "quadrants";
  s.image = std::make_shared<const std::string>(
      quadrantsPng({image::Rgb{255, 0, 0}, image::Rgb{0, 255, 0}, image::Rgb{128, 128, 128}, image::Rgb{0, 0, 0}}));
  s.image_mime = "image/png";
  q.surface_materials = {s};
  q.triangle_surfaces = {0, 0};
  const RenderOptions o = small();
  const Image im = Renderer(o).render(q);
  const float grey = float(face::srgbToLinear(128 / 255.0));
  const struct {
    glm::vec2 at;
    glm::vec3 albedo;
  } quadrants[] = {{{-25, 80}, {1, 0, 0}}, {{25, 80}, {0, 1, 0}}, {{-25, 30}, glm::vec3(grey)}, {{25, 30}, {0, 0, 0}}};
  for (const auto& quadrant : quadrants) {
    const glm::ivec2 p = pixelAt(o, quadrant.at);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(im.pixel(p.x, p.y)[c], litDisplay(quadrant.albedo[c], p, c), 3)
          << "at (" << quadrant.at.x << ", " << quadrant.at.y << ") channel " << c;
  }
}

TEST(OwnLook, BaseColourAndVertexColoursMultiplyTheTexture) {
  face::TriangleMesh q = texturedSquare();
  face::SurfaceMaterial s;
  s.image = std::make_shared<const std::string>(quadrantsPng(
      {image::Rgb{255, 255, 255}, image::Rgb{255, 255, 255}, image::Rgb{255, 255, 255}, image::Rgb{255, 255, 255}}));
  s.base_colour = {0.5f, 1, 1, 1};
  q.surface_materials = {s};
  q.triangle_surfaces = {0, 0};
  q.vertex_colours.assign(4, glm::vec4(1, 0.25f, 1, 1));
  const RenderOptions o = small();
  const Image im = Renderer(o).render(q);
  const glm::ivec2 p = pixelAt(o, {0, 55});
  const glm::vec3 albedo(0.5f, 0.25f, 1);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(im.pixel(p.x, p.y)[c], litDisplay(albedo[c], p, c), 3) << c;
}

TEST(OwnLook, VertexColourOfWeightZeroIsThePalettes) {
  face::TriangleMesh plain = test::square(kCentre, kHalf, 0, Material::Lip);
  face::TriangleMesh weighted = plain;
  weighted.vertex_colours.assign(4, glm::vec4(0, 1, 0, 0));
  const Image a = Renderer(small()).render(plain), b = Renderer(small()).render(weighted);
  EXPECT_LT(test::meanDifference(a, b), 0.05);
}

TEST(OwnLook, OneRendererSwitchingLooksDrawsWhatFreshOnesDo) {
  face::TriangleMesh plain = test::sphere({0, 55, -45}, 60, 16, Material::Skin);
  face::TriangleMesh coloured = plain;
  coloured.vertex_colours.assign(plain.positions.size(), glm::vec4(0.1f, 0.4f, 0.8f, 1));
  Renderer renderer(small());
  const Image first = renderer.render(plain), second = renderer.render(coloured), third = renderer.render(plain);
  EXPECT_EQ(first.rgb, third.rgb);
  EXPECT_EQ(second.rgb, Renderer(small()).render(coloured).rgb);
  EXPECT_GT(test::meanDifference(first, second), 5);
}

TEST(OwnLook, VerticesSplitOnlyWhereTheirCornersDiffer) {
  face::TriangleMesh q = texturedSquare();
  q.surface_materials = {face::SurfaceMaterial{}};
  q.triangle_surfaces = {0, 0};
  const auto twoSided = [](Material) { return false; };
  OwnLookVertices joined = ownLookVertices(q, twoSided);
  EXPECT_EQ(joined.source.size(), 4u);  // the diagonal's UVs agree on both sides
  q.corner_uvs[3] = {0.5f, 0.5f};       // triangle 1's first corner (vertex 0) has another UV
  OwnLookVertices seam = ownLookVertices(q, twoSided);
  ASSERT_EQ(seam.source.size(), 5u);
  EXPECT_EQ(seam.source[seam.triangles[1].x], 0u);
  EXPECT_EQ(seam.uvs[seam.triangles[1].x], glm::vec2(0.5f, 0.5f));
  ASSERT_EQ(seam.runs.size(), 1u);
  EXPECT_EQ(seam.runs[0].count, 2u);
}

}  // namespace
}  // namespace phonoscope::render
