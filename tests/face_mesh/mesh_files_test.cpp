// Mesh files with a look of their own: OBJ with vt, usemtl groups and its MTL (Kd, d, Tr,
// map_Kd), PLY and OBJ vertex colours, read exactly; our own OBJ and PLY read back as our
// materials; bad MTL files refused in one line naming the file.
#include "face/mesh.h"

#include "image/image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

namespace phonoscope::face {
namespace {

namespace fs = std::filesystem;

fs::path folder() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("mesh_files_test_" + std::to_string(::getpid())) / "head";
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A quad of two triangles with a UV per corner, one in each of two materials.
const char* kQuadObj =
    "mtllib look.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.25 0.75\n"
    "usemtl painted\nf 1/1 2/2 3/3\n"
    "usemtl glass\nf 1/5 3/3 4/4\n";

// The message of what `read` throws ("" if nothing).
template <class F>
std::string failure(F read) {
  try {
    read();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ObjFiles, UvsGroupsAndMtlMaterialsReadExactly) {
  image::Image texture(2, 2, {10, 200, 30});
  image::writePng(texture, (folder() / "skin.png").string());
  writeFile(folder() / "look.mtl",
            "newmtl painted\nKd 0.5 0.25 1\nd 0.75\nmap_Kd skin.png\n"
            "newmtl glass\nKd 0.2 0.4 0.6\nTr 0.25\n");
  writeFile(folder() / "quad.obj", kQuadObj);
  const TriangleMesh m = readMesh((folder() / "quad.obj").string());
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
  EXPECT_EQ(m.materials, std::vector<Material>(4, Material::Skin));
  // OBJ's v runs up the image, face/mesh.h's down: v' = 1 - v.
  const std::vector<glm::vec2> uvs = {{0, 1}, {1, 1}, {1, 0}, {0.25f, 0.25f}, {1, 0}, {0, 0}};
  EXPECT_EQ(m.corner_uvs, uvs);
  ASSERT_EQ(m.surface_materials.size(), 2u);
  EXPECT_EQ(m.surface_materials[m.triangle_surfaces[0]].name, "painted");
  EXPECT_EQ(m.surface_materials[m.triangle_surfaces[1]].name, "glass");
  const SurfaceMaterial& painted = m.surface_materials[m.triangle_surfaces[0]];
  EXPECT_FLOAT_EQ(painted.base_colour.r, float(srgbToLinear(0.5)));
  EXPECT_FLOAT_EQ(painted.base_colour.g, float(srgbToLinear(0.25)));
  EXPECT_FLOAT_EQ(painted.base_colour.b, 1.f);
  EXPECT_FLOAT_EQ(painted.base_colour.a, 0.75f);
  ASSERT_TRUE(painted.image);
  EXPECT_EQ(*painted.image, readFile(folder() / "skin.png"));
  EXPECT_EQ(painted.image_mime, "image/png");
  const SurfaceMaterial& glass = m.surface_materials[m.triangle_surfaces[1]];
  EXPECT_FLOAT_EQ(glass.base_colour.g, float(srgbToLinear(0.4)));
  EXPECT_FLOAT_EQ(glass.base_colour.a, 0.75f);  // Tr 0.25: opacity 1 - 0.25
  EXPECT_FALSE(glass.image);
  EXPECT_TRUE(m.vertex_colours.empty());
}

TEST(ObjFiles, WithoutUvsOrMaterialsHasNone) {
  writeFile(folder() / "bare.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const TriangleMesh m = readMesh((folder() / "bare.obj").string());
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_TRUE(m.corner_uvs.empty());
  EXPECT_TRUE(m.triangle_surfaces.empty());
  EXPECT_TRUE(m.surface_materials.empty());
}

TEST(VertexColours, PlyAndObjColoursReadAsLinearLight) {
  writeFile(folder() / "coloured.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n"
            "0 0 0 255 0 0\n1 0 0 0 128 0\n0 1 0 10 20 30\n3 0 1 2\n");
  writeFile(folder() / "coloured.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0 0.1 0.2 0.3\nf 1 2 3\n");
  const glm::vec3 srgb[2][3] = {{{1, 0, 0}, {0, 128 / 255.f, 0}, {10 / 255.f, 20 / 255.f, 30 / 255.f}},
                                {{1, 0, 0}, {0, 0.5f, 0}, {0.1f, 0.2f, 0.3f}}};
  int k = 0;
  for (const char* name : {"coloured.ply", "coloured.obj"}) {
    const TriangleMesh m = readMesh((folder() / name).string());
    ASSERT_EQ(m.vertex_colours.size(), 3u) << name;
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.vertex_colours[v][c], srgbToLinear(srgb[k][v][c]), 1e-6) << name;
    EXPECT_EQ(m.vertex_colours[0].w, 1.f);
    EXPECT_EQ(m.materials, std::vector<Material>(3, Material::Skin)) << name;
    ++k;
  }
}

TEST(VertexColours, OurMaterialLabelsReadBackAsMaterials) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  mesh.materials = {Material::Lip, Material::Teeth, Material::Iris, Material::LipLine};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  for (const char* name : {"labels.ply", "labels.obj"}) {
    writeMesh(mesh, (folder() / name).string());
    const TriangleMesh back = readMesh((folder() / name).string());
    EXPECT_EQ(back.materials, mesh.materials) << name;
    EXPECT_TRUE(back.vertex_colours.empty()) << name;
    EXPECT_TRUE(back.surface_materials.empty()) << name;
  }
  // The MTL beside our OBJ: the materials in use, each triangle in its usemtl group.
  const std::string mtl = readFile(folder() / "labels.mtl"), obj = readFile(folder() / "labels.obj");
  EXPECT_NE(mtl.find("newmtl lip\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("newmtl teeth\n"), std::string::npos) << mtl;
  EXPECT_EQ(mtl.find("newmtl skin\n"), std::string::npos) << mtl;
  EXPECT_NE(obj.find("mtllib labels.mtl\n"), std::string::npos);
  EXPECT_NE(obj.find("usemtl lip\nf 1 2 3\nusemtl teeth\nf 2 4 3\n"), std::string::npos) << obj;
}

// Refused in one line naming the file at fault and the problem.
void expectRefused(const std::string& obj, const std::string& mtl, const std::string& file, const std::string& problem) {
  writeFile(folder() / "bad.obj", obj);
  if (!mtl.empty()) writeFile(folder() / "bad.mtl", mtl);
  const std::string message = failure([] { readMesh((folder() / "bad.obj").string()); });
  EXPECT_NE(message.find(file), std::string::npos) << message;
  EXPECT_NE(message.find(problem), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  fs::remove(folder() / "bad.mtl");
}

TEST(ObjFiles, BadMaterialFilesAreRefusedNamingTheFile) {
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nusemtl m\nf 1/1 2/1 3/1\n";
  expectRefused("mtllib missing.mtl\n" + quad, "", "missing.mtl", "not found");
  writeFile(folder().parent_path() / "outside.mtl", "newmtl m\nKd 1 0 0\n");
  expectRefused("mtllib ../outside.mtl\n" + quad, "", "outside.mtl", "outside the OBJ's folder");
  expectRefused("mtllib /etc/passwd\n" + quad, "", "passwd", "outside the OBJ's folder");
  expectRefused("mtllib bad.mtl\n" + quad, "newmtl m\nmap_Kd ../outside.mtl\n", "outside.mtl", "outside the OBJ's folder");
  expectRefused("mtllib bad.mtl\n" + quad, "newmtl m\nmap_Kd gone.png\n", "gone.png", "not found");
  writeFile(folder() / "text.png", "this is not an image");
  expectRefused("mtllib bad.mtl\n" + quad, "newmtl m\nmap_Kd text.png\n", "text.png", "not a PNG or JPEG");
  writeFile(folder() / "broken.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage after the signature");
  expectRefused("mtllib bad.mtl\n" + quad, "newmtl m\nmap_Kd broken.png\n", "broken.png", "unreadable image");
  // A PNG header declaring 9000 x 9000 pixels: refused before its pixels are decoded.
  const std::string ihdr = std::string("\0\0\0\x0dIHDR", 8) + std::string("\0\0\x23\x28\0\0\x23\x28\x08\x02\0\0\0", 13) + "crc!";
  writeFile(folder() / "huge.png", std::string("\x89PNG\r\n\x1a\n", 8) + ihdr);
  expectRefused("mtllib bad.mtl\n" + quad, "newmtl m\nmap_Kd huge.png\n", "huge.png", "9000x9000");
}

}  // namespace
}  // namespace phonoscope::face
