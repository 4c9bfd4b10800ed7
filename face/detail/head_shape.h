// Internal to the face library (face/detail/). The sculpted shape of the procedural head
// (SPEC 2.7, 10): a signed distance field made of smooth unions and subtractions of simple
// solids (ellipsoids, capsules, tapered capsules), placed from the SPEC 10 adult
// proportions and scaled by the head's proportions. The skin mesh samples it along rays
// from a point inside the head (face/detail/skin.h).
#pragma once

#include "face/head.h"

#include <Eigen/Core>

#include <map>
#include <string>

namespace phonoscope::face {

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
