// The renderer on meshes of known shape: back ends, determinism, framing and projection,
// views, anti-aliasing, shading modes, materials, bad options.
#include "render/render.h"
#include "probe.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace phonoscope;
using namespace phonoscope::render;
using face::Material;

namespace {

RenderOptions small(View view = View::Front) {
  RenderOptions o;
  o.width = 160, o.height = 120, o.view = view;
  return o;
}

// Centroid of the pixels that are not background, in the columns [x0, x1).
glm::vec2 centroid(const Image& im, const RenderOptions& o, int x0 = 0, int x1 = -1, int* count = nullptr) {
  if (x1 < 0) x1 = im.width;
  glm::dvec2 sum(0);
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (!test::isBackground(im, x, y, o)) sum += glm::dvec2(x + 0.5, y + 0.5), ++n;
  if (count) *count = n;
  return n ? glm::vec2(sum / double(n)) : glm::vec2(-1);
}

}  // namespace

TEST(Renderer, StartsHeadlessAndReportsItsBackEnd) {
  Renderer renderer(small());
  EXPECT_NE(renderer.description().find("EGL surfaceless"), std::string::npos) << renderer.description();
  Image im = renderer.render(test::sphere({0, 55, -45}, 80, 24, Material::Skin));
  EXPECT_EQ(im.width, 160);
  EXPECT_EQ(im.height, 120);
  EXPECT_EQ(im.rgb.size(), 160u * 120 * 3);
}

TEST(Renderer, EmptyMeshGivesTheBackgroundColour) {
  RenderOptions o = small();
  o.background = {0.2f, 0.4f, 0.6f};
  Image im = Renderer(o).render({});
  for (int y = 0; y < im.height; y += 7)
    for (int x = 0; x < im.width; x += 5) ASSERT_TRUE(test::isBackground(im, x, y, o, 1));
}

TEST(Renderer, SameInputsGiveTheSamePixels) {
  face::TriangleMesh mesh = test::sphere({0, 55, -45}, 80, 32, Material::Skin);
  face::append(mesh, test::sphere({0, 0, 30}, 15, 16, Material::Lip));
  Renderer a(small()), b(small());
  Image first = a.render(mesh), again = a.render(mesh), other = b.render(mesh);
  EXPECT_LT(test::meanDifference(first, again), 0.01);
  EXPECT_LT(test::meanDifference(first, other), 0.01);
}

TEST(Renderer, OSMesaFallbackDrawsTheSameImage) {
  face::TriangleMesh mesh = test::sphere({0, 55, -45}, 80, 32, Material::Skin);
  RenderOptions o = small();
  Image egl = Renderer(o).render(mesh);
  o.backend = Backend::OSMesa;
  Renderer osmesa(o);
  EXPECT_NE(osmesa.description().find("OSMesa"), std::string::npos);
  EXPECT_LT(test::meanDifference(egl, osmesa.render(mesh)), 0.5);
}

// Frames drawn by several contexts in parallel come back in order, each as one context
// alone draws it.
TEST(Renderer, PipelinedFramesComeBackInOrder) {
  RenderOptions o = small();
  o.threads = 3;
  Renderer renderer(o);
  ASSERT_GE(renderer.capacity(), 3);
  std::vector<face::TriangleMesh> balls;
  for (int i = 0; i < renderer.capacity(); ++i)
    balls.push_back(test::sphere({-60.f + 120.f * i / renderer.capacity(), 55, 0}, 15, 16, Material::Skin));
  for (const auto& ball : balls) renderer.submit(ball);
  EXPECT_EQ(renderer.pending(), renderer.capacity());
  EXPECT_THROW(renderer.submit(balls[0]), std::logic_error);
  RenderOptions single = small();
  single.threads = 1;
  Renderer alone(single);
  float previousX = -1;
  for (const auto& ball : balls) {
    Image im = renderer.collect();
    float x = centroid(im, o).x;
    EXPECT_GT(x, previousX);
    previousX = x;
    EXPECT_LT(test::meanDifference(im, alone.render(ball)), 0.01);
  }
  EXPECT_EQ(renderer.pending(), 0);
  EXPECT_THROW(renderer.collect(), std::logic_error);
}

// A small ball lands where the view's camera projects its centre, in every view.
TEST(Views, ObjectsAppearWhereTheCameraProjectsThem) {
  for (View view : {View::Front, View::Side, View::ThreeQuarter, View::Mouth}) {
    RenderOptions o = small(view);
    glm::vec3 point = view == View::Mouth ? glm::vec3(12, -4, 8) : glm::vec3(30, 80, 10);
    float radius = view == View::Mouth ? 3.f : 8.f;
    Image im = Renderer(o).render(test::sphere(point, radius, 16, Material::Teeth));
    glm::vec2 expected = projectToImage(viewCameras(o)[0], point);
    glm::vec2 seen = centroid(im, o);
    EXPECT_NEAR(seen.x, expected.x, 1.0) << viewName(view);
    EXPECT_NEAR(seen.y, expected.y, 1.0) << viewName(view);
  }
}

TEST(Views, FrontShowsTheFacesLeftOnTheViewersRightAndSideLooksAlongX) {
  RenderOptions front = small(View::Front), side = small(View::Side);
  glm::vec3 left(60, 55, 0);  // +x: the face's left
  EXPECT_GT(projectToImage(viewCameras(front)[0], left).x, 80);
  // The side camera looks at the face's left from +x: the face (+z) is on the left.
  EXPECT_LT(projectToImage(viewCameras(side)[0], {0, 55, 20}).x,
            projectToImage(viewCameras(side)[0], {0, 55, -100}).x);
  // Up is up in every view.
  for (View view : {View::Front, View::Side, View::ThreeQuarter, View::Mouth}) {
    auto c = viewCameras(small(view))[0];
    EXPECT_LT(projectToImage(c, {0, 10, 0}).y, projectToImage(c, {0, -10, 0}).y) << viewName(view);
  }
}

TEST(Views, TheHeadFitsTheFrontAndTheMouthFillsTheCloseUp) {
  auto front = viewCameras(small(View::Front))[0];
  for (glm::vec3 p : {glm::vec3(-75, -60, 0), glm::vec3(75, 170, 0)}) {
    glm::vec2 q = projectToImage(front, p);
    EXPECT_TRUE(q.x > 0 && q.x < 160 && q.y > 0 && q.y < 120);
  }
  auto mouth = viewCameras(small(View::Mouth))[0];
  float width = projectToImage(mouth, {25, 0, 0}).x - projectToImage(mouth, {-25, 0, 0}).x;
  EXPECT_GT(width, 0.5f * 160);
  EXPECT_LT(width, 0.95f * 160);
}

TEST(Views, SplitPutsFrontLeftAndSideRight) {
  RenderOptions o = small(View::Split);
  auto cameras = viewCameras(o);
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].x, 0);
  EXPECT_EQ(cameras[1].x, 80);
  glm::vec3 point(30, 80, 10);
  Image im = Renderer(o).render(test::sphere(point, 8, 16, Material::Teeth));
  glm::vec2 left = centroid(im, o, 0, 80), right = centroid(im, o, 80, 160);
  glm::vec2 expectedLeft = projectToImage(cameras[0], point), expectedRight = projectToImage(cameras[1], point);
  EXPECT_NEAR(left.x, expectedLeft.x, 1.0);
  EXPECT_NEAR(left.y, expectedLeft.y, 1.0);
  EXPECT_NEAR(right.x, expectedRight.x, 1.0);
  EXPECT_NEAR(right.y, expectedRight.y, 1.0);
}

TEST(Views, NamesRoundTripAndUnknownNamesAreListed) {
  for (const std::string& name : viewNames()) EXPECT_EQ(viewName(parseView(name)), name);
  try {
    parseView("back");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("three-quarter"), std::string::npos);
  }
}

// A flat square of a non-specular material is one uniform colour: with one sample its
// pixels are that colour or the background; with four its slanted edges blend.
TEST(Renderer, MultisamplingBlendsEdges) {
  auto blended = [](int samples) {
    RenderOptions o = small();
    o.samples = samples;
    Image im = Renderer(o).render(test::square({0, 55, 0}, 50, 0.3f, Material::Cavity));
    const std::uint8_t* inside = im.pixel(80, 60);
    int count = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const std::uint8_t* p = im.pixel(x, y);
        bool flat = std::equal(p, p + 3, inside);
        if (!flat && !test::isBackground(im, x, y, o, 0)) ++count;
      }
    return count;
  };
  EXPECT_EQ(blended(1), 0);
  EXPECT_GT(blended(4), 100);  // the square's four edges, ~ 2 * 4 * 50 mm * 0.48 px/mm
}

TEST(Renderer, PhongAndGouraudDifferOnACoarseMesh) {
  face::TriangleMesh coarse = test::sphere({0, 55, 0}, 60, 6, Material::Iris);
  RenderOptions o = small();
  Image phong = Renderer(o).render(coarse);
  o.shading = Shading::Gouraud;
  Image gouraud = Renderer(o).render(coarse);
  int phongCount = 0, gouraudCount = 0;
  centroid(phong, o, 0, -1, &phongCount);
  centroid(gouraud, o, 0, -1, &gouraudCount);
  EXPECT_NEAR(phongCount, gouraudCount, 0.01 * phongCount);  // same coverage
  EXPECT_GT(test::meanDifference(phong, gouraud), 0.5);
  // Per-fragment lighting keeps the highlight that per-vertex lighting smears out.
  auto brightest = [](const Image& im) { return *std::max_element(im.rgb.begin(), im.rgb.end()); };
  EXPECT_GT(brightest(phong), brightest(gouraud));
}

TEST(Renderer, MaterialsReadAsSkinLipsTeethAndADarkCavity) {
  RenderOptions o = small();
  auto mean = [&](Material m) {
    Image im = Renderer(o).render(test::sphere({0, 55, 0}, 60, 24, m));
    glm::dvec3 sum(0);
    for (int y = 50; y < 70; ++y)
      for (int x = 70; x < 90; ++x) sum += glm::dvec3(im.pixel(x, y)[0], im.pixel(x, y)[1], im.pixel(x, y)[2]);
    return sum / 400.0;
  };
  glm::dvec3 skin = mean(Material::Skin), lip = mean(Material::Lip), teeth = mean(Material::Teeth),
             cavity = mean(Material::Cavity);
  EXPECT_GT(lip.r / lip.g, 1.3 * skin.r / skin.g);  // redder lips
  EXPECT_GT(teeth.g, skin.g);                       // teeth paler than skin
  EXPECT_LT(cavity.r + cavity.g + cavity.b, 0.2 * (skin.r + skin.g + skin.b));
}

// The mouth cavity is seen from inside: a cup open toward the camera is drawn although its
// inner faces are back faces; skin seen from inside is culled.
TEST(Renderer, CavityIsTwoSidedSkinIsCulledFromInside) {
  RenderOptions o = small();
  face::TriangleMesh cup = test::sphere({0, 55, -300}, 40, 16, Material::Cavity);
  // Only the far half: the camera sees the inside of a bowl.
  face::TriangleMesh bowl = cup;
  bowl.triangles.clear();
  for (const auto& t : cup.triangles)
    if (cup.positions[t.x].z < -300 && cup.positions[t.y].z < -300 && cup.positions[t.z].z < -300)
      bowl.triangles.push_back(t);
  int cavityPixels = 0;
  centroid(Renderer(o).render(bowl), o, 0, -1, &cavityPixels);
  EXPECT_GT(cavityPixels, 300);
  for (auto& m : bowl.materials) m = Material::Skin;
  int skinPixels = 0;
  centroid(Renderer(o).render(bowl), o, 0, -1, &skinPixels);
  EXPECT_EQ(skinPixels, 0);
}

TEST(Renderer, ComputesMissingNormals) {
  face::TriangleMesh mesh = test::sphere({0, 55, 0}, 60, 24, Material::Skin);
  Image given = Renderer(small()).render(mesh);
  mesh.normals.clear();
  EXPECT_LT(test::meanDifference(given, Renderer(small()).render(mesh)), 1.0);
}

TEST(Renderer, RejectsBadOptionsAndMeshes) {
  RenderOptions o = small();
  o.width = 0;
  EXPECT_THROW(Renderer{o}, std::runtime_error);
  o = small();
  o.samples = 3;
  EXPECT_THROW(Renderer{o}, std::runtime_error);
  o = small();
  o.background = {1.5f, 0, 0};
  EXPECT_THROW(Renderer{o}, std::runtime_error);
  o = small();
  o.threads = 0;
  EXPECT_THROW(Renderer{o}, std::runtime_error);
  face::TriangleMesh broken = test::square({0, 0, 0}, 10, 0, Material::Skin);
  broken.triangles.push_back({0, 1, 9});
  Renderer renderer(small());
  EXPECT_THROW(renderer.render(broken), std::runtime_error);
}

TEST(Options, TextFormsParseAndBadOnesNameTheText) {
  EXPECT_EQ(parseSize("640x480"), glm::ivec2(640, 480));
  EXPECT_THROW(parseSize("0x480"), std::runtime_error);
  EXPECT_THROW(parseSize("640x"), std::runtime_error);
  EXPECT_THROW(parseSize("640x480x2"), std::runtime_error);
  glm::vec3 hex = parseColour("#ff8000");
  EXPECT_FLOAT_EQ(hex.r, 1.f);
  EXPECT_NEAR(hex.g, 128 / 255.f, 1e-6);
  EXPECT_FLOAT_EQ(parseColour("0.1,0.2,0.3").b, 0.3f);
  EXPECT_THROW(parseColour("1.5,0,0"), std::runtime_error);
  EXPECT_THROW(parseColour("red"), std::runtime_error);
  EXPECT_EQ(parseShading("gouraud"), Shading::Gouraud);
  try {
    parseSize("0x0");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0x0"), std::string::npos);
  }
}
