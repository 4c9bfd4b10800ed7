// Heads that are not the default one, for the character tests and the rig benchmark: the
// procedural head made at another density and shape, kept without teeth and mouth cavity
// (its lips, skin and their seam, the eye linings, eyes and brows: one manifold skin with a
// mouth slit and small separate parts, as a user's head comes), its true landmarks the
// head builder's.
#pragma once

#include "face/face_model.h"

#include <map>
#include <string>

namespace phonoscope::test {

struct TestHead {
  face::TriangleMesh mesh;                       // materials all skin, as an OBJ brings them
  std::map<std::string, face::Vec3> landmarks;   // the rig's names, in the mesh's frame
};

// The head of `options` at rest with its lips at `lip_samples`, every point carried by
// x -> unit * x + shift (the landmarks too).
TestHead headWithoutMouthInterior(const face::HeadOptions& options, int lip_samples, double unit = 1,
                                  const face::Vec3& shift = face::Vec3::Zero());

}  // namespace phonoscope::test
