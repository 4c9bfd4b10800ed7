// A character: any head mesh made to speak with the project's muscles (issue 13). The
// head's own landmarks (found on a render, or given) carry it into the face frame by a
// similarity (a uniform scale and a shift: the head must face +z with +y up, as OBJ and
// glTF heads do), and the default rig onto it by the thin-plate warp of placeRig. Then its
// vertices move by the rig (jaw, muscles, protrusion: face/detail/deformer.h), its own lip
// vertices follow the Bezier lip patches by their patch coordinates (free-form
// deformation, thesis 3.4: face/detail/lip_binding.h), and, when the head has none, the
// procedural head's teeth and mouth cavity are added behind its lips. `rig --default`
// writes the built-in head's character, whose rig can be edited.
//
// The similarity is the least-squares one from the head's landmarks h_i to the default
// rig's d_i (centroids h, d):
//
//   s = sum (h_i - h).(d_i - d) / sum |h_i - h|^2,   t = d - s h,   x_face = s x_head + t.
#pragma once

#include "face/detail/lip_binding.h"
#include "face/detail/mouth_cut.h"
#include "face/face_model.h"
#include "face/mesh.h"
#include "face/pose.h"
#include "face/rig.h"

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phonoscope::face {

// The limits on a head mesh: checked before it is read.
inline constexpr std::uintmax_t kMaxHeadFileBytes = std::uintmax_t(256) << 20;  // 256 MiB
inline constexpr std::size_t kMaxHeadVertices = 1000000;

struct Similarity {
  double scale = 1;
  Vec3 shift{0, 0, 0};
  Vec3 operator()(const Vec3& p) const { return scale * p + shift; }
};

// The mouth landmarks every head needs; at least 5 landmarks in all (names of the rig's
// landmarks: defaultRig().landmarks).
const std::vector<std::string>& requiredLandmarks();

// How well the landmarks fitted, per landmark and over them all.
struct LandmarkFit {
  Vec3 head{0, 0, 0};   // in the head's own frame, as found or given
  Vec3 face{0, 0, 0};   // in the face frame
  double bend_mm = 0;   // from the default rig's landmark after the similarity: what the warp bends
  double image_px = NAN;  // found on a render: from the detected point to where its surface point projects
};
struct CharacterFit {
  std::string landmarks_from;  // "render" or the landmarks file
  std::map<std::string, LandmarkFit> landmarks;
  double mean_bend_mm = 0, worst_bend_mm = 0;
  std::string worst;                           // the landmark bent most
  int lip_vertices = 0;                        // head vertices following the lips
  double lip_rms_mm = 0, lip_max_mm = 0;       // their distance from the placed lip patches
};

struct CharacterRigging;  // the deformers, built when the character is made or read

struct Character {
  std::optional<FaceModel> builtin;  // the built-in head (rig --default); then nothing below is used
  std::string mesh_file;             // as the character file names it (relative to its folder)
  TriangleMesh head;                 // the head's mesh in the face frame, at rest
  std::string mesh_digest;           // of the mesh as read, to refuse one changed since rigging
  Similarity to_face;
  Rig rig;
  MouthCut mouth_cut;                // opened the head's touching lips (its vertices and triangles as read)
  std::vector<BoundVertex> lips;     // the head's lip vertices and their patch coordinates (of the cut mesh)
  bool added_teeth = false, added_cavity = false;
  CharacterFit fit;
  std::shared_ptr<const CharacterRigging> rigging;
};

// Reads an OBJ or PLY head (face/mesh.h), refusing, with the path and the problem, a file
// past the limits above, a mesh that is not manifold (an edge of more than two triangles, or
// two triangles that wind it the same way), and one made of several meshes (a second
// connected part at least a quarter of the largest's size whose bounds do not overlap the
// largest's: another head beside it). Parts other than the largest, such as eyes, teeth,
// hair or clothes, are kept and move rigidly with the skull or the jaw.
TriangleMesh readHeadMesh(const std::string& path);

// Rigs `head` (its own frame) from its landmarks there. A head whose lips touch, with no
// slit between them, is opened along their contact line (face/detail/mouth_cut.h: lips
// lying on each other in two rows, or one surface folding from the upper lip into the
// lower, which is cut open). Throws "source: problem" when required landmarks are missing,
// the head has no mouth opening (no slit, contact line or mouth bag: one smooth surface
// across the mouth), or the landmarks are degenerate.
Character rigCharacter(const TriangleMesh& head, const std::map<std::string, Vec3>& landmarks,
                       const std::string& source, const std::string& landmarks_from);

// Builds the character's deformers (after reading it, or changing its rig), gives the
// lip vertices the lip material when the mesh has no materials of its own, and tints its
// skin (face/skin_tint.h: head.skin_tints, from its rest positions and its rig's landmarks;
// none when the rig lacks one of skinTintLandmarks).
void bindCharacter(Character& character);

// FNV-1a (64 bits) over a mesh's positions and triangles, as 16 hex digits.
std::string meshDigest(const TriangleMesh& mesh);

// A landmarks file: {"landmarks": {NAME: [x, y, z], ...}}, NAME a rig landmark
// (mouth_corner_l/_r, upper_lip, lower_lip required; chin, menton, nose_tip, nose_base,
// nasion, eye_l/_r, jaw_joint_l/_r), in the head's own frame and units. Throws
// "path: problem", an unknown name among them.
std::map<std::string, Vec3> readLandmarks(const std::string& path);

// The built-in head with the default rig.
Character defaultCharacter();

// The character file: {"format":"phonoscope-character","version":1,"mesh":FILE|null,
// "mesh_digest","to_face":{"scale","shift"},"rig":{...},"lip_binding":[[vertex,patch,u,v,
// ox,oy,oz,share]...],"added":{"teeth","cavity"},"fit":{...}}, and when rigging cut the lips
// open, "mouth_cut":{"vertices","triangles"} (MouthCut). `mesh_file` is written as given
// (relative to the character file's folder).
std::string characterToJson(const Character& character, const std::string& mesh_file);
// Reads a character file and its mesh (resolved against the file's folder); throws
// "path: problem".
Character readCharacter(const std::string& path);

// The posed character as one mesh (the head, its small parts, added teeth and cavity), as
// poseMesh for the built-in face. Throws as poseMesh on a bad pose.
TriangleMesh poseCharacter(const Character& character, const Pose& pose, const PoseOptions& options = {});

}  // namespace phonoscope::face
