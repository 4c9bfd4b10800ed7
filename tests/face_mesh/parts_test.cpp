// The parts of the posed head: the mouth is closed at rest and opens with the jaw; teeth,
// tongue, eyes (gaze, pupil, blink) and mesh files.
#include "mesh_checks.h"

#include "face/eyes.h"
#include "face/measurements.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <unistd.h>

namespace phonoscope::face::test {
namespace {

const FaceModel& face() {
  static const FaceModel model = defaultFace();
  return model;
}

TEST(Mouth, ClosedAtRestOpenWithTheJaw) {
  auto rest = mouthView(face(), {});
  EXPECT_EQ(rest[Material::Cavity], 0);
  EXPECT_EQ(rest[Material::Teeth], 0);
  EXPECT_GT(rest[Material::Lip], 0);
  auto open = mouthView(face(), {{"jaw", 0.7}});
  EXPECT_GT(open[Material::Cavity], 10);
  EXPECT_GT(open[Material::Teeth], 3);
}

// Rodrigues rotation about the joint axis (SPEC 2.5), as the test's own formula.
Vec3 jawTurn(const Rig& rig, const Vec3& p, double jaw) {
  Vec3 axis = (rig.jaw.joint_l - rig.jaw.joint_r).normalized();
  return rig.jaw.joint_r + Eigen::AngleAxisd(jaw * rig.jaw.max_deg * M_PI / 180, axis) * (p - rig.jaw.joint_r);
}

TEST(Teeth, LowerTurnWithTheJawUpperStay) {
  const double jaw = 0.8;
  PosedFace posed = poseFace(face(), {{"jaw", jaw}, {"risorius_l", 0.6}, {"orbicularis_oris", 0.5}});
  const Head& head = face().head;
  ASSERT_EQ(posed.upper_teeth.end_vertex - posed.upper_teeth.first_vertex, head.teeth.upper.positions.size());
  ASSERT_EQ(posed.lower_teeth.end_vertex - posed.lower_teeth.first_vertex, head.teeth.lower.positions.size());
  for (size_t i = 0; i < head.teeth.upper.positions.size(); ++i)
    EXPECT_EQ(posed.mesh.positions[posed.upper_teeth.first_vertex + i], head.teeth.upper.positions[i]);
  double drop = 0;
  for (size_t i = 0; i < head.teeth.lower.positions.size(); ++i) {
    const glm::vec3& rest = head.teeth.lower.positions[i];
    Vec3 expected = jawTurn(face().rig, Vec3(rest.x, rest.y, rest.z), jaw);
    const glm::vec3& got = posed.mesh.positions[posed.lower_teeth.first_vertex + i];
    EXPECT_NEAR((Vec3(got.x, got.y, got.z) - expected).norm(), 0, 1e-3);
    drop = std::max(drop, double(rest.y - got.y));
  }
  EXPECT_GT(drop, 15);  // the lower incisors come well down
}

TEST(Teeth, UpperIncisorsJustBelowTheLipLineLowerBehindThem) {
  const auto& lips = face().rig.lips;
  const Vec3 line = lips.control[controlIndex(lips, kUpperRight, 3, 0)];
  float lowest = 1e9f, front = -1e9f;
  for (const auto& p : face().head.teeth.upper.positions)
    if (std::abs(p.x) < 4) lowest = std::min(lowest, p.y), front = std::max(front, p.z);
  EXPECT_GT(lowest, line.y() - 3.01);  // 2-3 mm below: they show with the lips apart
  EXPECT_LT(lowest, line.y() - 1.99);
  EXPECT_LT(front, line.z() - 3);  // behind the lips
  // The lower incisors' edges overlap the upper's by a normal overbite (2-4 mm), above the
  // lip line: the lower lip's inner edge, which turns with the jaw as they do, then leaves
  // them showing as the jaw opens.
  float lowerTop = -1e9f;
  for (const auto& p : face().head.teeth.lower.positions)
    if (std::abs(p.x) < 4) lowerTop = std::max(lowerTop, p.y);
  EXPECT_GT(lowerTop, line.y());
  EXPECT_GT(lowerTop - lowest, 2);
  EXPECT_LT(lowerTop - lowest, 4);
  // The lower canines (0.4-0.5 of the way from the midline to a mouth corner: the arch
  // scales with the mouth) are level with the incisors' edges within 1 mm, so they show
  // beside them as the jaw opens.
  const double halfWidth = 0.5 * std::abs(lips.control[face().rig.corner_l].x() - lips.control[face().rig.corner_r].x());
  float canineTop = -1e9f;
  for (const auto& p : face().head.teeth.lower.positions)
    if (std::abs(p.x) > 0.4 * halfWidth && std::abs(p.x) < 0.5 * halfWidth) canineTop = std::max(canineTop, p.y);
  EXPECT_NEAR(canineTop, lowerTop, 1.0);
  // Behind the upper arch: the two arches do not cross, closed or opening.
  for (double jaw : {0.0, 0.05, 0.15}) {
    const PosedFace posed = poseFace(face(), {{"jaw", jaw}});
    EXPECT_TRUE(intersections(posed.mesh, trianglesOf(posed.upper_teeth), trianglesOf(posed.lower_teeth)).empty())
        << "jaw " << jaw;
  }
}

// The tongue's tip (its part's first vertex, the ovoid's front pole) of a pose.
glm::vec3 tongueTip(const Pose& pose) {
  const PosedFace posed = poseFace(face(), pose);
  return posed.mesh.positions[posed.tongue.first_vertex];
}

// Hidden at rest, the tip behind the lower incisors and below their edges; tongue_tip_up
// lifts it to behind the upper incisors (/l t d n/), tongue_out brings it forward between
// the incisal edges (/th/): face/detail/tongue.h's targets, blended linearly.
TEST(Tongue, TipRisesAndComesForwardBetweenTheTeeth) {
  const auto& lips = face().rig.lips;
  const Vec3 line = lips.control[controlIndex(lips, kUpperRight, 3, 0)];
  float upperFront = -1e9f, upperEdge = 1e9f;
  for (const auto& p : face().head.teeth.upper.positions)
    if (std::abs(p.x) < 4) upperFront = std::max(upperFront, p.z), upperEdge = std::min(upperEdge, p.y);
  const glm::vec3 rest = tongueTip({}), up = tongueTip({{"tongue_tip_up", 1}});
  const glm::vec3 out = tongueTip({{"jaw", kTongueOutJaw}, {"tongue_out", 1}});
  const glm::vec3 half = tongueTip({{"jaw", kTongueOutJaw}, {"tongue_out", 0.5}});
  const glm::vec3 parted = tongueTip({{"jaw", kTongueOutJaw}});
  EXPECT_LT(rest.y, line.y() - 5);
  EXPECT_LT(rest.z, upperFront - 8);
  EXPECT_GT(up.y, upperEdge + 3);  // up behind the upper incisors
  EXPECT_LT(up.z, upperFront - 5);
  EXPECT_GT(out.z, upperFront);    // in front of the incisal edges
  Vec3 lowerEdge{0, -1e9, 0};  // the lower incisors' edge, turned with the jaw as far as out's
  for (const auto& p : face().head.teeth.lower.positions)
    if (std::abs(p.x) < 4 && p.y > lowerEdge.y()) lowerEdge = Vec3(p.x, p.y, p.z);
  lowerEdge = jawTurn(face().rig, lowerEdge, kTongueOutJaw);
  EXPECT_LT(out.y, upperEdge);  // between the incisal edges
  EXPECT_GT(out.y, lowerEdge.y() - 1.0) << lowerEdge.y();
  EXPECT_NEAR(glm::length(half - parted), 0.5 * glm::length(out - parted), 1e-3);
  EXPECT_EQ(mouthView(face(), {{"tongue_tip_up", 1}})[Material::Tongue], 0);  // the lips closed
}

// With the jaw closed tongue_out cannot bring the tip past the incisors: a /th/ blended into
// a closure (lips sealed, jaw 0) shows no tongue and keeps it behind the teeth; half the
// jaw's kTongueOutJaw lets it half out.
TEST(Tongue, StaysBehindTheClosedLips) {
  float upperFront = -1e9f;
  for (const auto& p : face().head.teeth.upper.positions)
    if (std::abs(p.x) < 4) upperFront = std::max(upperFront, p.z);
  const Pose closed{{"orbicularis_oris", 0.2}, {"tongue_out", 1}};
  EXPECT_LT(tongueTip(closed).z, upperFront - 8);
  EXPECT_EQ(mouthView(face(), closed)[Material::Tongue], 0);
  const glm::vec3 ajar = tongueTip({{"jaw", 0.5 * kTongueOutJaw}});
  const glm::vec3 half = tongueTip({{"jaw", 0.5 * kTongueOutJaw}, {"tongue_out", 1}});
  const glm::vec3 parted = tongueTip({{"jaw", kTongueOutJaw}});
  const glm::vec3 out = tongueTip({{"jaw", kTongueOutJaw}, {"tongue_out", 1}});
  EXPECT_NEAR(glm::length(half - ajar), 0.5 * glm::length(out - parted), 1e-3);  // out' = out min(1, jaw / kTongueOutJaw)
}

// The tongue turns with the jaw, as the lower incisors do (the same rotation).
TEST(Tongue, TurnsWithTheJaw) {
  const glm::vec3 rest = tongueTip({}), open = tongueTip({{"jaw", 0.6}});
  const Rig& rig = face().rig;
  const Vec3 expected = jawTurn(rig, Vec3(rest.x, rest.y, rest.z), 0.6);
  EXPECT_NEAR((Vec3(open.x, open.y, open.z) - expected).norm(), 0, 1e-2);
}

TEST(Eyes, BothLookAtTheFocus) {
  for (glm::vec3 focus : {glm::vec3(0, 60, 600), glm::vec3(300, 80, 400), glm::vec3(-250, -40, 300)}) {
    PoseOptions options;
    options.focus = focus;
    PosedFace posed = poseFace(face(), {}, options);
    for (int e = 0; e < 2; ++e) {
      const Vec3& c = face().head.eyes.centres[e];
      glm::vec3 pupil = posed.mesh.positions[posed.pupil[e]];
      Vec3 gaze = (Vec3(pupil.x, pupil.y, pupil.z) - c).normalized();
      Vec3 want = (Vec3(focus.x, focus.y, focus.z) - c).normalized();
      EXPECT_GT(gaze.dot(want), 1 - 1e-6) << "eye " << e;
      EXPECT_EQ(posed.mesh.materials[posed.pupil[e]], Material::Pupil);
      EXPECT_NEAR((Vec3(pupil.x, pupil.y, pupil.z) - c).norm(), face().head.eyes.radius, 1e-3);
    }
  }
}

double pupilRadius(const Pose& pose) {
  PosedFace posed = poseFace(face(), pose);
  const Vec3& c = face().head.eyes.centres[0];
  const glm::vec3 centre(c.x(), c.y(), c.z()), pole = posed.mesh.positions[posed.pupil[0]];
  glm::vec3 axis = glm::normalize(pole - centre);
  double widest = 0;
  for (unsigned v = posed.pupil[0]; v < posed.pupil[1]; ++v) {  // the left eyeball
    glm::vec3 d = posed.mesh.positions[v] - centre;
    if (posed.mesh.materials[v] == Material::Pupil && glm::dot(d, axis) > 0)
      widest = std::max(widest, double(glm::length(d - glm::dot(d, axis) * axis)));
  }
  return widest;
}

TEST(Eyes, PupilDilates) {
  EyeballOptions o;
  EXPECT_NEAR(pupilRadius({}), o.pupil_min_mm, 1e-3);
  EXPECT_NEAR(pupilRadius({{"pupil", 1}}), o.pupil_max_mm, 1e-3);
  EXPECT_NEAR(pupilRadius({{"pupil", 0.5}}), 0.5 * (o.pupil_min_mm + o.pupil_max_mm), 1e-3);
}

// The widest gap between the lid margins, and what a frontal ray at the eye centre sees.
std::pair<double, Material> eyeOpening(const Pose& pose, int e) {
  PosedFace posed = poseFace(face(), pose);
  double gap = 0;
  for (size_t j = 0; j < posed.upper_margin[e].size(); ++j)
    gap = std::max(gap, double(glm::length(posed.mesh.positions[posed.upper_margin[e][j]] -
                                            posed.mesh.positions[posed.lower_margin[e][j]])));
  const Vec3& c = face().head.eyes.centres[e];
  auto hit = firstHit(posed.mesh, glm::vec3(c.x(), c.y(), 200), glm::vec3(0, 0, -1));
  return {gap, hit.value_or(Material::Cavity)};
}

TEST(Eyes, BlinkClosesTheOpenings) {
  for (int e = 0; e < 2; ++e) {
    auto [open, seenOpen] = eyeOpening({}, e);
    EXPECT_GT(open, 8);
    EXPECT_TRUE(seenOpen == Material::Pupil || seenOpen == Material::Iris);
    auto [half, seenHalf] = eyeOpening({{"blink", 0.5}}, e);
    EXPECT_LT(half, 0.75 * open);
    auto [shut, seenShut] = eyeOpening({{"blink", 1}}, e);
    EXPECT_LT(shut, 1e-3);
    EXPECT_EQ(seenShut, Material::Skin);
  }
  // Closed lids leave the mesh closed.
  EdgeCounts c = countEdges(poseMesh(face(), {{"blink", 1}}).triangles);
  EXPECT_EQ(c.boundary + c.non_manifold + c.repeated_directed, 0);
}

// The lids rest on the eyeball: looking ahead, the upper margin covers the top 1-2 mm of
// the iris (radius EyeballOptions::iris_radius about the gaze axis) and the lower margin
// lies at the iris' lower edge (covering at most 1 mm of it, or 0.5 mm below it), where
// the margins cross the eye's centre.
TEST(Eyes, TheLidsRestOnTheIris) {
  const PosedFace posed = poseFace(face(), {});
  const double iris = EyeballOptions{}.iris_radius;
  for (int e = 0; e < 2; ++e) {
    const Vec3& c = face().head.eyes.centres[e];
    auto heightAtCentre = [&](const std::vector<unsigned>& margin) {
      for (size_t j = 0; j + 1 < margin.size(); ++j) {
        glm::vec3 a = posed.mesh.positions[margin[j]], b = posed.mesh.positions[margin[j + 1]];
        if ((a.x - c.x()) * (b.x - c.x()) <= 0)
          return a.y + (b.y - a.y) * (float(c.x()) - a.x) / (b.x - a.x) - c.y();
      }
      ADD_FAILURE() << "the margin does not cross the eye's centre";
      return 0.0;
    };
    const double upper = heightAtCentre(posed.upper_margin[e]), lower = heightAtCentre(posed.lower_margin[e]);
    EXPECT_GT(upper, iris - 2) << "eye " << e;
    EXPECT_LT(upper, iris - 1) << "eye " << e;
    EXPECT_LT(lower, -iris + 1) << "eye " << e;  // covering at most 1 mm of it
    EXPECT_GT(lower, -iris - 0.5) << "eye " << e;
  }
}

// The brows lie on the skin (within 0.55 mm of it at every vertex, their tops 0.2-0.5 mm
// proud of it) at rest and under the expressions that move them, which do move them.
TEST(Brows, LieOnTheSkinAndMoveWithIt) {
  const Pose rest;
  const PosedFace still = poseFace(face(), rest);
  for (const Pose& pose : {rest, Pose{{"frontalis_inner_l", 1}, {"frontalis_inner_r", 1}},
                           Pose{{"frontalis_outer_l", 1}, {"frontalis_outer_r", 0.5}},
                           Pose{{"corrugator_l", 1}, {"corrugator_r", 1}}, Pose{{"blink", 1}}}) {
    const PosedFace posed = poseFace(face(), pose);
    double farthest = 0, nearest = 1e9, moved = 0;
    for (unsigned v = posed.brows.first_vertex; v < posed.brows.end_vertex; ++v) {
      const glm::vec3& p = posed.mesh.positions[v];
      const double d = distanceToSurface(posed.mesh, p, posed.skin.first_triangle, posed.skin.end_triangle);
      farthest = std::max(farthest, d), nearest = std::min(nearest, d);
      moved = std::max(moved, double(glm::length(p - still.mesh.positions[v])));
    }
    EXPECT_LT(farthest, 0.55);
    EXPECT_GT(farthest, 0.4);  // the tops stand proud
    if (pose.count("frontalis_inner_l") || pose.count("corrugator_l")) {
      EXPECT_GT(moved, 2.0);
    }
  }
}

// The hair is a shell on the scalp above the hairline: 1 mm over the skin at the hairline
// to 6 mm behind it, its inside 0.3 mm under the skin; seen from above and behind it is hair,
// the forehead and the ears below the hairline are skin.
TEST(Hair, ShellOverTheScalp) {
  const PosedFace posed = poseFace(face(), {{"frontalis_inner_l", 1}, {"frontalis_outer_r", 1}});
  const PosedFace::Part& hair = posed.hair;
  ASSERT_GT(hair.end_vertex, hair.first_vertex);
  double thickest = 0;
  for (unsigned v = hair.first_vertex; v < hair.end_vertex; ++v) {
    const double d = distanceToSurface(posed.mesh, posed.mesh.positions[v], posed.skin.first_triangle,
                                       posed.skin.end_triangle);
    EXPECT_LT(d, 6.05);
    thickest = std::max(thickest, d);
  }
  EXPECT_GT(thickest, 5.5);
  const TriangleMesh& m = posed.mesh;
  EXPECT_EQ(firstHit(m, {0, 400, -97}, {0, -1, 0}), Material::Hair);      // the crown
  EXPECT_EQ(firstHit(m, {0, 120, -500}, {0, 0, 1}), Material::Hair);      // the back
  EXPECT_EQ(firstHit(m, {0, 150, 300}, {0, 0, -1}), Material::Hair);      // above the hairline
  EXPECT_EQ(firstHit(m, {0, 110, 300}, {0, 0, -1}), Material::Skin);      // the forehead
  EXPECT_EQ(firstHit(m, {300, 50, -100}, {-1, 0, 0}), Material::Skin);    // the ear
  EXPECT_EQ(firstHit(m, {-300, 50, -100}, {1, 0, 0}), Material::Skin);
  const EdgeCounts c = countEdges(m.triangles);
  EXPECT_EQ(c.boundary + c.non_manifold + c.repeated_directed, 0);
}

// The hair's edge is the hairline curve (face/detail/hair.h) on the skin, not the skin
// grid's steps: seen from the side, where the hairline falls behind the temple, and from
// the front over the forehead, hair gives way to skin within 1 mm of the curve's height.
TEST(Hair, EdgeFollowsTheHairline) {
  const TriangleMesh m = poseMesh(face(), {});
  auto hairline = [](double z) {  // the default face's, as the header writes it
    auto step = [](double e0, double e1, double x) {
      const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
      return t * t * (3 - 2 * t);
    };
    return 128 - 48 * step(-45, -105, z) - 50 * step(-130, -175, z);
  };
  auto edge = [&](const glm::vec3& origin, const glm::vec3& dir) {  // highest y with skin
    for (float y = 160; y > 40; y -= 0.1f)
      if (firstHit(m, {origin.x, y, origin.z}, dir) == Material::Skin) return double(y);
    return 0.0;
  };
  double worst = 0;
  for (float z = -50; z >= -100; z -= 2.5f)
    for (float side : {1.f, -1.f}) worst = std::max(worst, std::abs(edge({side * 300, 0, z}, {-side, 0, 0}) - hairline(z)));
  for (float x = -40; x <= 40; x += 5) worst = std::max(worst, std::abs(edge({x, 0, 300}, {0, 0, -1}) - hairline(100)));
  EXPECT_LT(worst, 1.0);
}

// The neck joins clothed shoulders: beside the neck there is skin, below and beside it at
// the shoulders cloth, directly under the neck's side, and before the chest.
TEST(Shoulders, TheNeckEndsInTheShoulders) {
  const TriangleMesh m = poseMesh(face(), {});
  EXPECT_EQ(firstHit(m, {300, -70, -95}, {-1, 0, 0}), Material::Skin);    // the neck
  EXPECT_EQ(firstHit(m, {300, -150, -95}, {-1, 0, 0}), Material::Cloth);  // a shoulder
  EXPECT_EQ(firstHit(m, {-300, -150, -95}, {1, 0, 0}), Material::Cloth);
  EXPECT_EQ(firstHit(m, {56, -60, -95}, {0, -1, 0}), Material::Cloth);    // under the neck's side
  EXPECT_EQ(firstHit(m, {0, -140, 300}, {0, 0, -1}), Material::Cloth);    // the chest
}

// The rendered lips are the fitted mouth model's: the corners and outer midpoints of the
// posed mesh are MouthModel's named points (the same jaw, muscles and protrusion).
TEST(Pose, LipsAgreeWithTheMouthModel) {
  MouthModel model(face().rig);
  std::mt19937 rng(21);
  for (int k = 0; k < 5; ++k) {
    Pose pose = randomMouthPose(rng);
    MouthMeasures m = measureMouth(model, pose);
    PosedFace posed = poseFace(face(), pose);
    // Outer ring order: right corner (0), upper midpoint (n-1), left corner, lower midpoint.
    const int n = PoseOptions{}.lip_samples;
    const std::pair<const char*, int> at[] = {{"corner_r", 0}, {"upper_outer_mid", n - 1},
                                              {"corner_l", 2 * (n - 1)}, {"lower_outer_mid", 3 * (n - 1)}};
    ASSERT_EQ(posed.lip_ring.size(), 4u * (n - 1));
    for (auto [name, index] : at) {
      const glm::vec3& p = posed.mesh.positions[posed.lip_ring[index]];
      EXPECT_NEAR((Vec3(p.x, p.y, p.z) - m.points.at(name)).norm(), 0, 1e-4) << name << ", pose " << k;
    }
  }
}

// The jaw and the lids stretch the skin but never fold it: no skin triangle turns over (its
// normal more than 90 degrees from the rest one) as the jaw opens, the eyes shut, or in the
// expressions of thesis 4.6. (Strong depressor and risorius together, above ~0.8 each, can
// turn a cheek triangle by the muscle fields themselves.)
TEST(Pose, SkinDoesNotFold) {
  const PosedFace rest = poseFace(face(), {});
  auto normal = [](const TriangleMesh& m, const glm::uvec3& t) {
    return glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
  };
  std::vector<Pose> poses = {{{"jaw", 0.5}}, {{"jaw", 1.0}}, {{"blink", 1.0}}};
  for (const char* name : {"happy", "sad", "angry", "surprise", "fear"}) poses.push_back(expressionPose(name));
  for (const Pose& pose : poses) {
    PosedFace posed = poseFace(face(), pose);
    ASSERT_EQ(posed.skin.end_triangle, rest.skin.end_triangle);
    int folded = 0;
    for (size_t t = posed.skin.first_triangle; t < posed.skin.end_triangle; ++t)
      folded += glm::dot(normal(rest.mesh, rest.mesh.triangles[t]), normal(posed.mesh, posed.mesh.triangles[t])) < 0;
    EXPECT_EQ(folded, 0) << (pose.empty() ? "" : pose.begin()->first);
  }
}

TEST(Pose, RejectsUnknownOrOutOfRangeTensions) {
  EXPECT_THROW(poseMesh(face(), {{"jaww", 0.5}}), std::runtime_error);
  EXPECT_THROW(poseMesh(face(), {{"jaw", 1.5}}), std::runtime_error);
  EXPECT_THROW(poseMesh(face(), {{"blink", std::nan("")}}), std::runtime_error);
  PoseOptions options;
  options.lip_samples = 1;
  EXPECT_THROW(poseMesh(face(), {}, options), std::runtime_error);
  options.lip_samples = 65;
  EXPECT_THROW(poseMesh(face(), {}, options), std::runtime_error);
  // A head bound to one rig, posed with another that has other muscles.
  FaceModel mixed = face();
  mixed.rig.sheets.clear();
  EXPECT_THROW(poseMesh(mixed, {}), std::runtime_error);
  bindHead(mixed.head, mixed.rig);
  EXPECT_NO_THROW(poseMesh(mixed, {}));
}

// The render's speed follows the triangle count: the face within 22000 triangles, the
// hair's shell (outside, inside and rim, ~2.2 scalp triangles each) and the shoulders
// within 8000 more.
TEST(Head, TriangleBudget) {
  const PosedFace posed = poseFace(face(), {});
  const size_t triangles = posed.mesh.triangles.size();
  const size_t added = (posed.hair.end_triangle - posed.hair.first_triangle) +
                       (posed.shoulders.end_triangle - posed.shoulders.first_triangle);
  EXPECT_GT(triangles - added, 10000u);
  EXPECT_LT(triangles - added, 22000u);
  EXPECT_LT(added, 8000u);
}

TEST(MeshFiles, ObjAndPlyRoundTrip) {
  TriangleMesh mesh = poseMesh(face(), {{"jaw", 0.4}, {"zygomatic_major_l", 0.7}});
  auto dir = std::filesystem::temp_directory_path() / ("face_mesh_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* ext : {".obj", ".ply"}) {
    std::string path = (dir / (std::string("head") + ext)).string();
    writeMesh(mesh, path);
    TriangleMesh back = readMesh(path);
    ASSERT_EQ(back.positions.size(), mesh.positions.size()) << ext;
    ASSERT_EQ(back.triangles.size(), mesh.triangles.size()) << ext;
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      ASSERT_LT(glm::length(back.positions[i] - mesh.positions[i]), 1e-3f) << ext << " vertex " << i;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) ASSERT_EQ(back.triangles[t], mesh.triangles[t]) << ext;
    EXPECT_EQ(back.materials, mesh.materials) << ext;
    EXPECT_TRUE(back.vertex_colours.empty() && back.surface_materials.empty()) << ext;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace phonoscope::face::test
