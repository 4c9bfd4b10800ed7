// The default face rendered: a posed mouth changes the image only around the mouth, an
// opening jaw shows more of the dark mouth cavity, every view shows the face, and its
// cheeks read redder than its forehead (the skin tint).
#include "face/face_model.h"
#include "face/material.h"
#include "face/skin_tint.h"
#include "render/render.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace phonoscope;
using namespace phonoscope::render;

namespace {

RenderOptions frontOptions() {
  RenderOptions o;
  o.width = 320, o.height = 240;
  return o;
}

// Pixel rectangle [x0, x1) x [y0, y1) covering a face-frame box seen by `camera`.
struct Rect {
  int x0, y0, x1, y1;
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};
Rect projectBox(const ViewCamera& camera, glm::vec3 lo, glm::vec3 hi) {
  Rect r{1 << 30, 1 << 30, -1, -1};
  for (int k = 0; k < 8; ++k) {
    glm::vec3 p(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
    glm::vec2 q = projectToImage(camera, p);
    r.x0 = std::min(r.x0, int(std::floor(q.x))), r.x1 = std::max(r.x1, int(std::ceil(q.x)) + 1);
    r.y0 = std::min(r.y0, int(std::floor(q.y))), r.y1 = std::max(r.y1, int(std::ceil(q.y)) + 1);
  }
  return r;
}

int maxChannelDifference(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
  return d;
}

// The mouth and the reach of its muscles (SPEC 10: the lip corners at x = +-25, the
// zygomatic's cheekbone attachment ~45 mm up and out of them, the depressors' ~25 mm
// below, the orbicularis ellipse 30 x 15): x +-60, y -55..+40 mm, in front of the ears.
const glm::vec3 kMouthLo(-60, -55, -40), kMouthHi(60, 40, 30);

// Dark mouth-cavity pixels (all channels below 60) in the mouth box.
int cavityPixels(const Image& im, const Rect& mouth) {
  int n = 0;
  for (int y = std::max(0, mouth.y0); y < std::min(im.height, mouth.y1); ++y)
    for (int x = std::max(0, mouth.x0); x < std::min(im.width, mouth.x1); ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      n += p[0] < 60 && p[1] < 60 && p[2] < 60;
    }
  return n;
}

}  // namespace

TEST(FaceRender, PosedMouthChangesTheImageOnlyAroundTheMouth) {
  RenderOptions o = frontOptions();
  Renderer renderer(o);
  Image rest = renderer.render(face::poseMesh(test::defaultModel(), {}));
  face::Pose pose{{"orbicularis_oris", 0.6}, {"zygomatic_major_l", 0.8}, {"zygomatic_major_r", 0.8},
                  {"risorius_l", 0.5}, {"depressor_anguli_r", 0.5}};
  Image posed = renderer.render(face::poseMesh(test::defaultModel(), pose));
  Rect mouth = projectBox(viewCameras(o)[0], kMouthLo, kMouthHi);
  int inside = 0, outside = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x)
      if (maxChannelDifference(rest, posed, x, y) > 6) ++(mouth.contains(x, y) ? inside : outside);
  EXPECT_GT(inside, 400);
  EXPECT_EQ(outside, 0);
  // The change is centred on the projected mouth centre (the smile is symmetric enough).
  glm::vec2 centre = projectToImage(viewCameras(o)[0], {0, 0, 0});
  double sx = 0;
  int n = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x)
      if (maxChannelDifference(rest, posed, x, y) > 6) sx += x + 0.5, ++n;
  EXPECT_NEAR(sx / n, centre.x, 0.08 * (mouth.x1 - mouth.x0));
}

TEST(FaceRender, OpeningTheJawShowsMoreOfTheDarkCavity) {
  RenderOptions o = frontOptions();
  Renderer renderer(o);
  const ViewCamera camera = viewCameras(o)[0];
  Rect mouth = projectBox(camera, kMouthLo, kMouthHi);
  // Closed, the lips meet in a dark line: at most a pixel thick across the mouth's width.
  const float line = projectToImage(camera, {25, 0, 0}).x - projectToImage(camera, {-25, 0, 0}).x;
  int previous = -1;
  for (double jaw : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    int dark = cavityPixels(renderer.render(face::poseMesh(test::defaultModel(), {{"jaw", jaw}})), mouth);
    if (jaw == 0.0) {
      EXPECT_LT(dark, line) << "closed at rest";
    }
    EXPECT_GT(dark, previous) << "jaw " << jaw;
    previous = dark;
  }
  // Wide open, the opening is a good part of the mouth box (Fromkin's /a/: ~41 x 11 mm).
  EXPECT_GT(previous, 300);
}

TEST(FaceRender, EveryViewShowsTheFace) {
  face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), {{"jaw", 0.4}});
  for (const std::string& name : viewNames()) {
    RenderOptions o = frontOptions();
    o.view = parseView(name);
    Image im = Renderer(o).render(mesh);
    for (const ViewCamera& c : viewCameras(o)) {
      int face = 0;
      for (int y = c.y; y < c.y + c.height; ++y)
        for (int x = c.x; x < c.x + c.width; ++x) face += !test::isBackground(im, x, y, o);
      double share = double(face) / (c.width * c.height);
      if (o.view == View::Mouth)
        EXPECT_GT(share, 0.99) << name;  // the close-up is all face
      else
        EXPECT_TRUE(share > 0.25 && share < 0.8) << name << " " << share;
      // The mouth is in the picture and looks dark when open.
      glm::vec2 m = projectToImage(c, {0, -4, 10});
      EXPECT_TRUE(m.x > c.x && m.x < c.x + c.width && m.y > 0 && m.y < c.height) << name;
    }
  }
}

TEST(FaceRender, GouraudAndPhongAgreeOnTheWholeButNotInDetail) {
  face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), {{"jaw", 0.3}});
  RenderOptions o = frontOptions();
  Image phong = Renderer(o).render(mesh);
  o.shading = Shading::Gouraud;
  Image gouraud = Renderer(o).render(mesh);
  double d = test::meanDifference(phong, gouraud);
  EXPECT_GT(d, 0.05);
  EXPECT_LT(d, 3.0);
}

namespace {

// The face posed, with a look of its own when `own` (each vertex its material's colour:
// drawn by the own-look path).
face::TriangleMesh posedFace(const face::Pose& pose, bool own) {
  face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), pose);
  if (own)
    for (face::Material m : mesh.materials) {
      const glm::dvec3 c = face::linearRgb(m);
      mesh.vertex_colours.emplace_back(c.r, c.g, c.b, 1.0);
    }
  return mesh;
}

}  // namespace

// A renderer redraws only where the mesh changed since its last frame; each frame of a
// talking sequence (held frames, rest, other views among them) must still be the frame a
// renderer drawing it afresh gives, by either path.
TEST(FaceRender, RedrawingWhatChangedGivesTheFramesDrawnAfresh) {
  std::vector<face::Pose> poses;
  for (int i = 0; i < 10; ++i)
    poses.push_back({{"jaw", 0.25 + 0.25 * std::sin(0.9 * i)}, {"orbicularis_oris", 0.2 + 0.2 * std::cos(0.6 * i)},
                     {"zygomatic_major_l", i % 3 ? 0.3 : 0.0}});
  poses.insert(poses.begin() + 4, poses[3]);  // a held frame
  poses.push_back({});                        // back to rest
  poses.push_back(face::expressionPose("surprise"));
  for (const auto& [view, own] : {std::pair{View::Front, false}, {View::Split, false}, {View::Front, true}}) {
    RenderOptions o = frontOptions();
    o.view = view;
    Renderer sequence(o);
    std::vector<Image> frames;
    for (const face::Pose& p : poses) {
      if (sequence.pending() == sequence.capacity()) frames.push_back(sequence.collect());
      sequence.submit(posedFace(p, own));
    }
    while (sequence.pending() > 0) frames.push_back(sequence.collect());
    ASSERT_EQ(frames.size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      SCOPED_TRACE(std::string(viewName(view)) + (own ? " own look" : "") + " frame " + std::to_string(k));
      RenderOptions one = o;
      one.threads = 1;
      const Image afresh = Renderer(one).render(posedFace(poses[k], own));
      int worst = 0, differing = 0;
      for (int y = 0; y < afresh.height; ++y)
        for (int x = 0; x < afresh.width; ++x) {
          const int d = maxChannelDifference(frames[k], afresh, x, y);
          worst = std::max(worst, d);
          differing += d > 0;
        }
      EXPECT_LE(worst, 2);
      EXPECT_LE(differing, afresh.width * afresh.height / 1000);
    }
  }
}

namespace {

// The mean r/g of a 5 x 5 pixel patch where the front skin vertex nearest (x, y) in the
// frontal plane projects.
double rednessNear(const Image& im, const ViewCamera& camera, const face::TriangleMesh& mesh, double x, double y) {
  std::size_t best = 0;
  double bestD = 1e30;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3& p = mesh.positions[v];
    const double d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    if (mesh.materials[v] == face::Material::Skin && mesh.normals[v].z > 0.5f && d < bestD) best = v, bestD = d;
  }
  const glm::vec2 q = projectToImage(camera, mesh.positions[best]);
  double r = 0, g = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const std::uint8_t* p = im.pixel(int(q.x) + dx, int(q.y) + dy);
      r += p[0], g += p[1];
    }
  return r / g;
}

}  // namespace

// The skin's tint (face/skin_tint.h, thesis 8.6.2) reads in a front render: the cheek is
// redder (r/g) than the forehead, and by more than with the tints left out (where the only
// difference is the light's).
TEST(FaceRender, TheCheeksRenderRedderThanTheForehead) {
  const RenderOptions o = frontOptions();
  const ViewCamera camera = viewCameras(o).front();
  const face::TriangleMesh tinted = face::poseMesh(test::defaultModel(), {});
  face::TriangleMesh uniform = tinted;
  uniform.skin_tints.clear();
  const Image withTints = Renderer(o).render(tinted), without = Renderer(o).render(uniform);
  const auto regions = face::skinRegions(test::defaultModel().head.landmarks, {});
  const auto at = [&](const Image& im, const char* name) {
    for (const face::SkinRegion& r : regions)
      if (std::string(r.name) == name) return rednessNear(im, camera, tinted, r.centre_x, r.centre_y);
    ADD_FAILURE() << "no region " << name;
    return 0.0;
  };
  const double cheek = at(withTints, "cheek"), forehead = at(withTints, "forehead");
  std::printf("r/g with tints: cheek %.3f, forehead %.3f; without: %.3f, %.3f\n", cheek, forehead,
              at(without, "cheek"), at(without, "forehead"));
  EXPECT_GT(cheek, forehead);
  // Linear r/g: cheek x 1.05 / 0.97, forehead x 1.024 / 1.04; displayed (gamma 2) the
  // square roots: 4 % and -0.8 %, less the mottling's +-1 %.
  EXPECT_GT(cheek, 1.025 * at(without, "cheek"));
  EXPECT_LT(forehead, 1.005 * at(without, "forehead"));
}

// Tints that change while the geometry holds redraw the whole frame: a renderer that drew
// the face with, then without, then with its tints gives each frame as drawn afresh.
TEST(FaceRender, ChangedTintsRedrawWhatTheyColour) {
  RenderOptions o = frontOptions();
  o.threads = 1;  // one canvas draws the sequence
  const face::TriangleMesh tinted = face::poseMesh(test::defaultModel(), {});
  face::TriangleMesh uniform = tinted;
  uniform.skin_tints.clear();
  Renderer sequence(o);
  const std::vector<const face::TriangleMesh*> frames = {&tinted, &uniform, &tinted};
  for (const face::TriangleMesh* mesh : frames) {
    const Image drawn = sequence.render(*mesh), afresh = Renderer(o).render(*mesh);
    EXPECT_EQ(drawn.rgb, afresh.rgb);
  }
  EXPECT_NE(Renderer(o).render(tinted).rgb, Renderer(o).render(uniform).rgb);
}
