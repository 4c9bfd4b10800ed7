// Internal to the face library (face/detail/). A character's parts bound to its rig, built
// once and shared by every pose: the lips' control points, the head's skin (jaw weight and
// protrusion weight of each vertex from the rig, every muscle), its small parts (eyes,
// teeth: each turned with the jaw or not, as its centre lies), and the teeth and cavity
// added behind the lips.
#pragma once

#include "face/detail/cavity.h"
#include "face/detail/deformer.h"
#include "face/detail/teeth.h"

#include <memory>
#include <vector>

namespace phonoscope::face {

struct Character;

struct CharacterRigging {
  explicit CharacterRigging(const Character& character);
  Deformer lips;                      // the lip control points
  std::vector<unsigned> skin_vertices, part_vertices;  // of the head mesh
  Deformer skin, parts;
  double rest_width;                  // W at rest (mouthWidth)
  std::unique_ptr<Teeth> teeth;       // added ones
  std::unique_ptr<Deformer> lower_teeth;
  std::unique_ptr<Cavity> cavity;     // an added one
  std::unique_ptr<BlendedDeformer> cavity_deformer;
};

// The head mesh's connected parts, largest first (each a list of its vertices; vertices
// of no triangle are left out).
std::vector<std::vector<unsigned>> connectedParts(const TriangleMesh& mesh);

}  // namespace phonoscope::face
