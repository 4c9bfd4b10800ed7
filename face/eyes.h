// The eyes (SPEC 2.7): eyeballs with sclera, iris and pupil, turned so both look at a focus
// point; the pupil dilates; the upper lids close over them (blink); and a lining of the
// socket behind the lid margins, so the skin has no open edge at the eye openings.
#pragma once

#include "face/mesh.h"

#include <Eigen/Core>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace phonoscope::face {

// The eyeballs of a head: left (+x), right.
struct Eyes {
  std::array<Eigen::Vector3d, 2> centres{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double radius = 12;  // SPEC 10
};

// One eye opening in the skin, the lids: the margins meet at the canthi. Indices are skin
// vertices.
struct EyeOpening {
  std::vector<unsigned> upper, lower;  // margins, inner to outer canthus; both start and end
                                       // at the same canthus vertices
  std::vector<unsigned> lid;           // upper-lid skin that follows a blink (margin included)
  std::vector<int> lid_column;         // per lid vertex: the index in `upper` it follows
  std::vector<float> lid_weight;       // per lid vertex: share of the lid's closing rotation
  bool forward = true;                 // skin triangles run along `upper` in its order
};

struct EyeballOptions {
  double radius = 12;          // SPEC 10
  double iris_radius = 6;      // mm on the sphere's front
  double pupil_min_mm = 1.8;   // pupil radius at pupil = 0
  double pupil_max_mm = 4.5;   // at pupil = 1
  int segments = 24;           // around the gaze axis
  double max_turn_deg = 50;    // the gaze's largest angle from straight ahead (+z): about
                               // the eye's range of motion (45-50 deg from the primary
                               // position, e.g. a profile camera is looked at askance)
};

// An eyeball about `centre` looking at `focus` (turned at most max_turn_deg from +z, toward
// it), the pupil at `pupil` in 0..1. Vertex 0 is the pupil's centre (the front pole); the
// sphere is closed.
TriangleMesh eyeball(const Eigen::Vector3d& centre, const Eigen::Vector3d& focus, double pupil,
                     const EyeballOptions& options = {});

// Closes the upper lid by `blink` in 0..1: the lid turns about the horizontal axis through
// the eyeball's centre so at 1 the upper margin lies on the lower one. `skin` holds the
// posed skin positions.
void closeLid(const EyeOpening& eye, const Eigen::Vector3d& centre, double blink,
              std::vector<glm::vec3>& skin);

// Appends the socket's lining to `mesh`: from the lid margins (their vertices in `mesh`,
// `upper` and `lower` inner to outer canthus) back around the eyeball to a pole behind it,
// at `radius` from the centre; wound to continue the skin, whose triangles run along
// `upper` in its order when `skin_forward`.
void addSocketLining(const Eigen::Vector3d& centre, const std::vector<unsigned>& upper,
                     const std::vector<unsigned>& lower, bool skin_forward, double radius,
                     TriangleMesh& mesh);

}  // namespace phonoscope::face
