// Geometry and topology checks on triangle meshes for the face mesh tests: edge counts,
// triangle-triangle intersection, ray casting.
#pragma once

#include "face/face_model.h"

#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <random>
#include <vector>

namespace phonoscope::face::test {

struct EdgeCounts {
  int boundary = 0;          // undirected edges used by one triangle
  int non_manifold = 0;      // used by more than two
  int repeated_directed = 0; // directed edges used twice (inconsistent winding)
  int degenerate = 0;        // triangles with a repeated vertex
};
EdgeCounts countEdges(const std::vector<glm::uvec3>& triangles);

// Whether two triangles cross (a proper crossing: touching within `tolerance` mm is not).
bool trianglesIntersect(const glm::vec3 a[3], const glm::vec3 b[3], double tolerance = 1e-4);

// Pairs (i, j), i in `first`, j in `second` (triangle indices of `mesh`), that intersect
// and share no vertex.
std::vector<std::pair<size_t, size_t>> intersections(const TriangleMesh& mesh,
                                                     const std::vector<size_t>& first,
                                                     const std::vector<size_t>& second);

// The material of the first triangle hit by the ray from `origin` along `dir`.
std::optional<Material> firstHit(const TriangleMesh& mesh, const glm::vec3& origin, const glm::vec3& dir);

// Random tensions in range for the fitted mouth set (SPEC 2.1).
Pose randomMouthPose(std::mt19937& rng);

// Triangle indices of a part.
std::vector<size_t> trianglesOf(const PosedFace::Part& part);

// Crossing pairs between the lips and the seam and skin triangles within 45 mm of them.
size_t lipSkinCrossings(const FaceModel& model, const Pose& pose, int lip_samples);

// Crossing pairs between the inner parts and the outer: cavity and teeth against skin and
// lips, teeth against the cavity, the upper arch against the lower.
size_t innerPartCrossings(const FaceModel& model, const Pose& pose);

// What frontal rays on a 2 mm grid over the mouth (corner to corner, 20 below to 10 above
// the lip line) see first.
std::map<Material, int> mouthView(const FaceModel& model, const Pose& pose);

// Distance from p to the nearest triangle of the mesh's triangles [first, end).
double distanceToSurface(const TriangleMesh& mesh, const glm::vec3& p, size_t first, size_t end);

}  // namespace phonoscope::face::test
