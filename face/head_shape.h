// The sculpted shape of the procedural head (SPEC 2.7, 10): a signed distance field made of
// smooth unions and subtractions of simple solids (ellipsoids, capsules, tapered capsules),
// placed from the SPEC 10 adult proportions and scaled by the head options. The skin mesh
// samples it along rays from a point inside the head (face/head.h).
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>

namespace phonoscope::face {

// Proportions of a head, as scales of the SPEC 10 adult (each 0.75..1.3).
struct HeadProportions {
  double face_width = 1.0;   // across: cheekbones 135, jaw angles 105, pupils 63, mouth 50
  double face_length = 1.0;  // up and down: nasion to chin 120, nose base to lip line 20
  double nose_size = 1.0;    // nose length, projection (tip 20 in front of the lips), alae 35
};

class HeadShape {
 public:
  explicit HeadShape(const HeadProportions& proportions);  // throws on a scale out of range

  // Signed distance (mm, approximate, never more than the true distance by much): negative
  // inside the skin.
  double distance(const Eigen::Vector3d& p) const;

  // Where the skin is along the ray from `origin` in unit direction `dir`: the outermost
  // crossing within `reach` mm (sphere tracing inward from outside).
  double outermostHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double reach) const;

  // The rig's landmark names at this head's own geometry (mouth corners, lip borders, chin,
  // menton, nose tip and base, nasion, eye centres, jaw joints).
  const std::map<std::string, Eigen::Vector3d>& landmarks() const { return landmarks_; }

  // A point inside the head from which every skin point is seen once (rays sample the skin).
  Eigen::Vector3d rayOrigin() const;

  // Where a point of the canonical (default-proportion) head goes on this head.
  Eigen::Vector3d place(const Eigen::Vector3d& canonical) const;

  double eyeRadius() const { return 12.0; }

 private:
  double canonicalDistance(const Eigen::Vector3d& q) const;
  HeadProportions p_;
  std::map<std::string, Eigen::Vector3d> landmarks_;
};

}  // namespace phonoscope::face
