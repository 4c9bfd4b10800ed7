// PLY files are checked before OpenMesh reads them (face/detail/ply_check.h): the files a
// fuzzer found to hang OpenMesh's reader are refused, as are counts the body cannot hold,
// values that are no numbers of their type and faces naming missing vertices; PLY files the
// program writes, ASCII files with comments and binary ones read as before.
#include "face/detail/ply_check.h"
#include "face/mesh.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace phonoscope::face::test {
namespace {

std::string writeFile(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

const std::string kTetraBody = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string tetraHeader(const std::string& vertex_element) {
  return "ply\nformat ascii 1.0\ncomment a tetrahedron\n" + vertex_element +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 4\n"
         "property list uchar int vertex_indices\nend_header\n";
}

std::string refusal(const std::string& path) {
  try {
    readCheckedPly(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PlyCheck, AGoodAsciiFileReads) {
  const std::string path = writeFile("tetra.ply", tetraHeader("element vertex 4") + kTetraBody);
  EXPECT_EQ(refusal(path), "");
  EXPECT_EQ(readMesh(path).triangles.size(), 4u);
}

TEST(PlyCheck, ThePlyTheProgramWritesReads) {
  TriangleMesh mesh = readMesh(writeFile("tetra2.ply", tetraHeader("element vertex 4") + kTetraBody));
  mesh.materials[2] = Material::Lip;
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "written.ply").string();
  writeMesh(mesh, path);
  EXPECT_EQ(refusal(path), "");
  EXPECT_EQ(readMesh(path).materials[2], Material::Lip);
}

TEST(PlyCheck, ABinaryFileReads) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&bytes](auto value) { bytes.append(reinterpret_cast<const char*>(&value), sizeof value); };
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put(c);
  for (const auto& f : {glm::ivec3(0, 2, 1), glm::ivec3(0, 1, 3), glm::ivec3(0, 3, 2), glm::ivec3(1, 2, 3)}) {
    put(std::uint8_t(3));
    put(f.x), put(f.y), put(f.z);
  }
  const std::string path = writeFile("binary.ply", bytes);
  EXPECT_EQ(refusal(path), "");
  const TriangleMesh mesh = readMesh(path);  // from the checked bytes
  ASSERT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.positions[3], glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NE(refusal(writeFile("short.ply", bytes.substr(0, bytes.size() - 60))), "");
}

TEST(PlyCheck, AnElementWithoutACountIsRefusedNotLoopedOn) {
  const std::string path = writeFile("nocount.ply", tetraHeader("element vertevertex_indices") + kTetraBody);
  EXPECT_EQ(refusal(path), path + ": PLY: an element without a name and a count");
  EXPECT_THROW(readMesh(path), std::runtime_error);
}

TEST(PlyCheck, CountsTheBodyCannotHoldAreRefusedBeforeReading) {
  const std::string path = writeFile("huge.ply", tetraHeader("element vertex 4000000000") + kTetraBody);
  EXPECT_EQ(refusal(path), path + ": PLY: element vertex counts 4000000000, more than the file holds");
}

TEST(PlyCheck, ANegativeListLengthIsRefusedNotLoopedOn) {
  const std::string path = writeFile("negative.ply", tetraHeader("element vertex 4") +
                                                         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1-3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(path), path + ": PLY: a value that is not a number: \"1-3\"");
  const std::string spaced = writeFile("negative2.ply", tetraHeader("element vertex 4") +
                                                            "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 -3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(spaced), spaced + ": PLY: a value out of its integer type's range");
}

TEST(PlyCheck, BadBodiesAreRefused) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  EXPECT_NE(refusal(writeFile("g.ply", tetraHeader("element vertex 4") + vertices + "3 0 2 9\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")), "");
  EXPECT_NE(refusal(writeFile("h.ply", tetraHeader("element vertex 4") + vertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2\n")), "");
  EXPECT_NE(refusal(writeFile("i.ply", tetraHeader("element vertex 4") + vertices + "3 0 2 1.5\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")), "");
  EXPECT_NE(refusal(writeFile("j.ply", tetraHeader("element vertex 4") + "0 0 x\n" + vertices.substr(6) + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")), "");
}

TEST(PlyCheck, AHeaderLineWithAControlCharacterIsRefusedNotLoopedOn) {
  // Found by fuzzing: a vertical tab ended the format line for OpenMesh, not for this check.
  const std::string path = writeFile("vtab.ply", "ply\nformat ascii 1.0\velement vertex 4\nend_header\n0 \n3 0 3 2\n");
  EXPECT_EQ(refusal(path), path + ": PLY: a header line with a control character");
  EXPECT_NE(refusal(writeFile("trailing.ply", "ply\nformat ascii 1.0 x\nend_header\n")), "");
  EXPECT_NE(refusal(writeFile("long.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x y\nend_header\n0\n")), "");
}

TEST(PlyCheck, OtherMalformedHeadersAreRefused) {
  EXPECT_NE(refusal(writeFile("a.ply", "plx\n")), "");
  EXPECT_NE(refusal(writeFile("b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty floot x\nend_header\n0\n")), "");
  EXPECT_NE(refusal(writeFile("c.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n")), "");
  EXPECT_NE(refusal(writeFile("d.ply", "ply\nformat ascii 2.0\nend_header\n")), "");
  EXPECT_NE(refusal(writeFile("e.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n")), "");
  EXPECT_NE(refusal(writeFile("f.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2 3\n")), "");
}

}  // namespace
}  // namespace phonoscope::face::test
