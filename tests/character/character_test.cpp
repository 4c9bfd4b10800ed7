// A head that is not the default one is rigged automatically and speaks. The head is the
// procedural head made again at another density (a 6-sample mouth ring, coarser rows) and
// shape (wider, shorter, a bigger nose), without teeth or mouth cavity (test_head.h), and
// written in centimetres, moved off the origin, as OBJ: nothing of the default face's frame
// is left. Its true landmarks are the head builder's; the rigging never sees them.
#include "test_head.h"
#include "cli/program.h"
#include "common/statistics.h"
#include "face/character.h"
#include "face/face_model.h"
#include "image/image.h"
#include "render/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

using namespace phonoscope;
namespace fs = std::filesystem;

namespace {

constexpr double kUnit = 0.1;                  // the test head is in centimetres
const face::Vec3 kShift(2.0, 160.0, -3.0);     // and stands 1.6 m up, off centre

face::HeadOptions otherHead() {
  face::HeadOptions o;
  o.mouth_ring_samples = 6;
  o.face_row_step_deg = 2.6;
  o.back_step_deg = 9;
  o.proportions.face_width = 1.12;
  o.proportions.face_length = 0.93;
  o.proportions.nose_size = 1.15;
  return o;
}

const test::TestHead& testHead() {
  static const test::TestHead head = test::headWithoutMouthInterior(otherHead(), 6, kUnit, kShift);
  return head;
}

fs::path folder() {
  static const fs::path f = [] {
    fs::path p = test::scratch("character");
    face::writeMesh(testHead().mesh, (p / "head.obj").string());
    return p;
  }();
  return f;
}

test::Ran runPhonoscope(const std::vector<std::string>& args) {
  test::Start start;
  start.args = {"--quiet"};
  start.args.insert(start.args.end(), args.begin(), args.end());
  start.folder = folder();
  return test::runProgram(start);
}

// The character rigged from the render (once for the suite).
const face::Character& rigged() {
  static const face::Character c = [] {
    const test::Ran ran = runPhonoscope({"rig", "head.obj", "-o", "head.character.json"});
    EXPECT_EQ(ran.status, 0) << ran.err;
    return face::readCharacter((folder() / "head.character.json").string());
  }();
  return c;
}

double mm(const face::Vec3& a, const face::Vec3& b) { return (a - b).norm() / kUnit; }

}  // namespace

TEST(Character, LandmarksFoundOnTheRenderMatchTheHeadsOwn) {
  const face::Character& c = rigged();
  EXPECT_EQ(c.fit.landmarks_from, "render");
  double sum = 0;
  for (const auto& [name, fit] : c.fit.landmarks) {
    ASSERT_TRUE(testHead().landmarks.count(name)) << name;
    const double error = mm(fit.head, testHead().landmarks.at(name));
    sum += error;
    // The landmark model on an untextured render (measured: eyes 9 mm, nasion 12 mm, the
    // lower lip 6 mm off); the mouth corners snapped to the slit's ends.
    const double limit = name.rfind("mouth_", 0) == 0 ? 2.5 : name == "upper_lip" || name == "lower_lip" ? 7 : 13;
    EXPECT_LT(error, limit) << name;
    std::printf("%s: %.2f mm from the head's own\n", name.c_str(), error);
  }
  EXPECT_GE(c.fit.landmarks.size(), 9u);
  EXPECT_LT(sum / c.fit.landmarks.size(), 6.0);
  // The head is bigger than the default one: the similarity's scale undoes the centimetres.
  EXPECT_NEAR(c.to_face.scale, 1 / kUnit, 0.15 / kUnit);
}

TEST(Character, ItsOwnLipsAreBoundAndTeethAndCavityAdded) {
  const face::Character& c = rigged();
  EXPECT_TRUE(c.added_teeth && c.added_cavity);
  EXPECT_GT(c.fit.lip_vertices, 50);
  EXPECT_LT(c.fit.lip_rms_mm, 1.5);
  // Opening the jaw moves the head's own lower lip down with the Bezier lower lip and
  // leaves its upper lip nearly where it was.
  auto nearest = [&](const face::Vec3& head) {
    const face::Vec3 target = c.to_face(head);
    unsigned best = 0;
    for (unsigned v = 1; v < c.head.positions.size(); ++v)
      if (glm::distance(c.head.positions[v], glm::vec3(target.x(), target.y(), target.z())) <
          glm::distance(c.head.positions[best], glm::vec3(target.x(), target.y(), target.z())))
        best = v;
    return best;
  };
  const unsigned upper = nearest(testHead().landmarks.at("upper_lip")), lower = nearest(testHead().landmarks.at("lower_lip"));
  const face::TriangleMesh rest = face::poseCharacter(c, {}), open = face::poseCharacter(c, {{"jaw", 0.6}});
  EXPECT_LT(open.positions[lower].y - rest.positions[lower].y, -8.0);
  EXPECT_LT(std::abs(open.positions[upper].y - rest.positions[upper].y), 1.0);
}

TEST(Character, ItsRenderedMouthOpensAndClosesWithTheJawTrack) {
  rigged();
  std::string frames = "{\"fps\":25,\"frames\":[";
  std::vector<double> jaw;
  for (int k = 0; k < 24; ++k) {
    jaw.push_back(0.35 * (1 - std::cos(2 * M_PI * k / 12.0)));
    frames += (k ? "," : "") + std::string("{\"jaw\":") + std::to_string(jaw.back()) + "}";
  }
  test::writeFile(folder() / "jaw.json", frames + "]}");
  fs::remove_all(folder() / "frames");
  fs::create_directories(folder() / "frames");
  const test::Ran ran = runPhonoscope({"render", "jaw.json", "--character", "head.character.json", "--size", "320x240",
                                    "-o", "frames/"});
  ASSERT_EQ(ran.status, 0) << ran.err;
  render::RenderOptions o;
  o.width = 320, o.height = 240;
  const render::ViewCamera camera = render::viewCameras(o).front();
  const glm::vec2 lo = render::projectToImage(camera, {-30, 10, 0}), hi = render::projectToImage(camera, {30, -40, 0});
  std::vector<double> dark;
  for (int k = 0; k < 24; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", k);
    const image::Image im = image::readPng((folder() / "frames" / name).string());
    int n = 0;
    for (int y = int(lo.y); y < int(hi.y); ++y)
      for (int x = int(lo.x); x < int(hi.x); ++x) {
        const std::uint8_t* p = im.pixel(x, y);
        n += p[0] < 60 && p[1] < 60 && p[2] < 60;
      }
    dark.push_back(n);
  }
  const double r = common::pearson(dark, jaw);
  std::printf("dark mouth pixels against the jaw track: r = %.3f, closed %g, at the peak %g\n", r, dark[0], dark[6]);
  EXPECT_GT(r, 0.9);
  EXPECT_LT(dark[0], 30) << "closed at rest";
  EXPECT_GT(dark[6], 150) << "open at the track's peak";
}

namespace {

std::string landmarksJson(const std::map<std::string, face::Vec3>& points) {
  std::string out = "{\"landmarks\":{";
  for (const auto& [name, p] : points)
    out += (out.back() == '{' ? "\"" : ",\"") + name + "\":[" + std::to_string(p.x()) + "," + std::to_string(p.y()) +
           "," + std::to_string(p.z()) + "]";
  return out + "}}";
}

// The head with its lips fused: the slit's two edges (the upper and lower lips' inner lines,
// which meet at rest) welded into one.
face::TriangleMesh fusedLips(face::TriangleMesh mesh) {
  std::map<std::pair<unsigned, unsigned>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  auto inMouth = [&](unsigned v) {
    const face::Vec3 p = (face::Vec3(mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z) - kShift) / kUnit;
    return std::abs(p.x()) < 35 && std::abs(p.y()) < 12 && p.z() > -15;
  };
  std::vector<unsigned> slit;
  for (const auto& [edge, n] : directed)
    if (!directed.count({edge.second, edge.first}) && inMouth(edge.first)) slit.push_back(edge.first);
  std::map<unsigned, unsigned> weld;
  for (unsigned a : slit)
    for (unsigned b : slit)
      if (a < b && !weld.count(a) && glm::distance(mesh.positions[a], mesh.positions[b]) < 0.05f) weld[b] = a;
  for (auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (weld.count(t[k])) t[k] = weld[t[k]];
  face::computeNormals(mesh);
  return mesh;
}

face::TriangleMesh twoHeads() {
  face::TriangleMesh mesh = testHead().mesh, other = testHead().mesh;
  for (auto& p : other.positions) p.x += 30;  // 30 cm to the side
  face::append(mesh, other);
  return mesh;
}

face::TriangleMesh ball() {
  face::TriangleMesh mesh;
  const int rows = 24, columns = 48;
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j < columns; ++j) {
      const double a = M_PI * i / rows, b = 2 * M_PI * j / columns;
      mesh.positions.emplace_back(90 * std::sin(a) * std::sin(b), 90 * std::cos(a), 90 * std::sin(a) * std::cos(b));
      mesh.materials.push_back(face::Material::Skin);
    }
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      const unsigned a = i * columns + j, b = i * columns + (j + 1) % columns;
      if (i > 0) mesh.triangles.emplace_back(a, a + columns, b);
      if (i + 1 < rows) mesh.triangles.emplace_back(b, a + columns, b + columns);
    }
  return mesh;
}

// The one line a refused head gets: status 1, naming the file and the problem.
void expectRefused(const std::vector<std::string>& args, const std::string& file, const std::string& problem) {
  const test::Ran ran = runPhonoscope(args);
  EXPECT_EQ(ran.status, 1) << ran.err;
  ASSERT_EQ(ran.errLines().size(), 1u) << ran.err;
  EXPECT_NE(ran.err.find(file), std::string::npos) << ran.err;
  EXPECT_NE(ran.err.find(problem), std::string::npos) << ran.err;
  EXPECT_FALSE(fs::exists(folder() / "refused.json"));
}

}  // namespace

TEST(Character, ALandmarksFileOverridesTheRender) {
  std::map<std::string, face::Vec3> truth = testHead().landmarks;
  test::writeFile(folder() / "truth.json", landmarksJson(truth));
  const test::Ran ran = runPhonoscope({"rig", "head.obj", "--landmarks", "truth.json", "-o", "given.json"});
  ASSERT_EQ(ran.status, 0) << ran.err;
  const face::Character c = face::readCharacter((folder() / "given.json").string());
  EXPECT_EQ(c.fit.landmarks_from, "truth.json");
  ASSERT_EQ(c.fit.landmarks.size(), truth.size());
  for (const auto& [name, fit] : c.fit.landmarks) EXPECT_LT(mm(fit.head, truth.at(name)), 1e-3) << name;
  truth.erase("mouth_corner_l");
  test::writeFile(folder() / "partial.json", landmarksJson(truth));
  expectRefused({"rig", "head.obj", "--landmarks", "partial.json", "-o", "refused.json"}, "partial.json",
                "landmark 'mouth_corner_l' is missing");
}

TEST(Character, BadMeshesAreRefusedWithTheirProblem) {
  face::writeMesh(fusedLips(testHead().mesh), (folder() / "fused.obj").string());
  test::writeFile(folder() / "truth.json", landmarksJson(testHead().landmarks));
  expectRefused({"rig", "fused.obj", "--landmarks", "truth.json", "-o", "refused.json"}, "fused.obj",
                "no mouth opening");
  face::writeMesh(twoHeads(), (folder() / "two.obj").string());
  expectRefused({"rig", "two.obj", "-o", "refused.json"}, "two.obj", "several meshes");
  face::writeMesh(ball(), (folder() / "ball.obj").string());
  expectRefused({"rig", "ball.obj", "-o", "refused.json"}, "ball.obj", "no face found");
  test::writeFile(folder() / "fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  expectRefused({"rig", "fin.obj", "-o", "refused.json"}, "fin.obj", "not manifold");
  test::writeFile(folder() / "huge.ply",
                  "ply\nformat binary_little_endian 1.0\nelement vertex 2000000\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n");
  fs::resize_file(folder() / "huge.ply", 2000000 * 12 + 4096);  // a body of that size, sparse: zero vertices
  expectRefused({"rig", "huge.ply", "-o", "refused.json"}, "huge.ply", "past the limit");
}
