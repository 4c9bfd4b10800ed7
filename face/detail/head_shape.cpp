#include "face/detail/head_shape.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace phonoscope::face {

namespace {

using V = Eigen::Vector3d;

// Ellipsoid, the first-order distance estimate k0 (k0 - 1) / k1.
double ellipsoid(const V& p, const V& c, const V& r) {
  V q = (p - c).cwiseQuotient(r);
  double k0 = q.norm();
  double k1 = q.cwiseQuotient(r).norm();
  return k1 > 1e-12 ? k0 * (k0 - 1) / k1 : -r.minCoeff();
}

// A capsule whose radius runs linearly from ra at a to rb at b.
double taperedCapsule(const V& p, const V& a, const V& b, double ra, double rb) {
  V ab = b - a;
  double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - (ra + t * (rb - ra));
}

// Polynomial smooth minimum and maximum with blend width k.
double smin(double a, double b, double k) {
  double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k / 4;
}
double smax(double a, double b, double k) { return -smin(-a, -b, k); }

// Elliptic cylinder along y from y0 to y1 with semi-axes rx, rz about (cx, cz).
double neck(const V& p, double cx, double cz, double rx, double rz, double y0, double y1) {
  Eigen::Vector2d q((p.x() - cx) / rx, (p.z() - cz) / rz);
  double k0 = q.norm(), k1 = Eigen::Vector2d(q.x() / rx, q.y() / rz).norm();
  double across = k1 > 1e-12 ? k0 * (k0 - 1) / k1 : -std::min(rx, rz);
  double along = std::max(y0 - p.y(), p.y() - y1);
  return std::max(across, along) > 0
             ? Eigen::Vector2d(std::max(across, 0.0), std::max(along, 0.0)).norm()
             : std::max(across, along);
}

// An ellipsoid turned by yaw (about y, toward -z for the ear's back) then pitch (about x).
double turnedEllipsoid(const V& p, const V& c, const V& r, double yaw_deg, double pitch_deg) {
  Eigen::Matrix3d turn = (Eigen::AngleAxisd(yaw_deg * M_PI / 180, V::UnitY()) *
                          Eigen::AngleAxisd(pitch_deg * M_PI / 180, V::UnitX()))
                             .toRotationMatrix();
  return ellipsoid(c + turn.transpose() * (p - c), c, r);
}

// Canonical landmarks (SPEC 10 adult; the default rig's landmarks).
const V kNoseBase{0, 20, 0};
const V kNoseTip{0, 26, 22};
const V kEye{31.5, 66, -12};

// The nose about its base at unit size.
double nose(const V& q) {
  double d = taperedCapsule(q, {0, 73, -10}, {0, 33, 9}, 4.6, 8.2);   // bridge
  d = smin(d, ellipsoid(q, {0, 25.5, 13}, {9, 8.5, 9}), 6);          // tip
  for (double s : {-1.0, 1.0}) {
    d = smin(d, ellipsoid(q, {s * 10.5, 22, 4}, {7.5, 6.5, 8}), 6);  // alae
  }
  for (double s : {-1.0, 1.0}) {
    d = smax(d, -ellipsoid(q, {s * 5.5, 19.0, 9.0}, {3.0, 2.2, 5.0}), 1.5);  // nostrils
  }
  return d;
}

}  // namespace

HeadShape::HeadShape(const HeadProportions& proportions) : p_(proportions) {
  for (auto [name, value] : {std::pair<const char*, double>{"face_width", p_.face_width},
                             {"face_length", p_.face_length}, {"nose_size", p_.nose_size}})
    if (!(value >= 0.75 && value <= 1.3))
      throw std::runtime_error(std::string("head: ") + name + " = " + std::to_string(value) +
                               " is outside 0.75..1.3");
  const std::map<std::string, V> canonical = {
      {"mouth_corner_l", {25, 0, -7}}, {"mouth_corner_r", {-25, 0, -7}},
      {"upper_lip", {0, 8, 0}},        {"lower_lip", {0, -10, -1}},
      {"chin", {0, -36, -2}},          {"menton", {0, -45, -12}},
      {"nose_tip", kNoseTip},          {"nose_base", kNoseBase},
      {"nasion", {0, 75, -4}},         {"eye_l", kEye},
      {"eye_r", {-kEye.x(), kEye.y(), kEye.z()}},
      {"jaw_joint_l", {55, 27, -85}},  {"jaw_joint_r", {-55, 27, -85}},
  };
  for (const auto& [name, q] : canonical) {
    V c = q;
    if (name == "nose_tip") c = kNoseBase + (q - kNoseBase) * p_.nose_size;
    landmarks_[name] = place(c);
  }
}

V HeadShape::place(const V& c) const { return {c.x() * p_.face_width, c.y() * p_.face_length, c.z()}; }

V HeadShape::rayOrigin() const { return place({0, 45, -88}); }

// The skull and face in canonical millimetres (SPEC 10 adult), without the eyes and nose.
double HeadShape::canonicalDistance(const V& q) const {
  double d = ellipsoid(q, {0, 104, -97}, {74, 78, 96});            // cranium
  d = smin(d, ellipsoid(q, {0, 42, -58}, {63, 62, 58}), 20);       // face
  d = smin(d, neck(q, 0, -95, 50, 54, -125, 60), 16);              // neck
  d = smin(d, ellipsoid(q, {0, -12, -52}, {47, 34, 48}), 14);      // lower face
  for (double s : {-1.0, 1.0}) {
    d = smin(d, ellipsoid(q, {s * 22, 82, -12}, {25, 10, 11}), 10);     // brow ridge
    d = smin(d, ellipsoid(q, {s * 45, 50, -40}, {23, 16, 27}), 14);     // cheekbone
    d = smin(d, ellipsoid(q, {s * 30, 22, -30}, {24, 24, 23}), 16);     // cheek
    d = smin(d, taperedCapsule(q, {s * 14, -38, -18}, {s * 44, -26, -70}, 8, 9), 14);   // jaw
    d = smin(d, taperedCapsule(q, {s * 44, -26, -70}, {s * 49, 20, -84}, 9, 8), 14);    // ramus
  }
  d = smin(d, ellipsoid(q, {0, 0, -44}, {40, 55, 45}), 10);        // muzzle
  d = smin(d, ellipsoid(q, {0, 86, -10}, {14, 8, 11}), 8);         // glabella
  d = smin(d, ellipsoid(q, {0, -34, -15.5}, {17, 11, 13.5}), 8);   // chin
  d = smax(d, -taperedCapsule(q, {-12, -21, 2.5}, {12, -21, 2.5}, 4, 4), 4);  // mentolabial sulcus
  d = smax(d, -taperedCapsule(q, {0, 10, 3.2}, {0, 18, 2.2}, 2.5, 2.5), 2);   // philtrum
  return d;
}

double HeadShape::distance(const V& p) const {
  const V q(p.x() / p_.face_width, p.y() / p_.face_length, p.z());
  const double scale = std::min({p_.face_width, p_.face_length, 1.0});  // keeps it a bound
  double d = canonicalDistance(q) * scale;
  // The eyes keep their size whatever the proportions: sockets and lids about the eyeball.
  for (const char* name : {"eye_l", "eye_r"}) {
    const V& eye = landmarks_.at(name);
    d = smax(d, -ellipsoid(p, eye + V{0, 2, 9}, {18, 12, 10}), 8);   // eye socket
    d = smin(d, ellipsoid(p, eye, {15.8, 13.4, 13.4}), 3);           // eyelids
  }
  for (double s : {-1.0, 1.0}) {
    V ear{s * 71, 53, -100};
    double e = turnedEllipsoid(q, ear, {7.5, 29, 16}, s * -10, -10);           // auricle
    e = smin(e, ellipsoid(q, ear + V{s * 1.5, -22, 3}, {6, 9, 8}), 6);       // lobe
    e = smax(e, -ellipsoid(q, ear + V{s * 7.5, -4, 2}, {4, 10, 7.5}), 4);    // concha
    d = smin(d, e * scale, 8);
  }
  d = smax(d, -ellipsoid(q, {0, 75.5, 1.5}, {10, 4.5, 6}) * scale, 4);  // nasion
  const double n = p_.nose_size;
  return smin(d, nose(kNoseBase + (q - kNoseBase) / n) * n * scale, 4);
}

double HeadShape::outermostHit(const V& origin, const V& dir, double reach) const {
  auto at = [&](double t) { return distance(origin + t * dir); };
  double t = reach;
  for (int k = 0; k < 500 && t > 0; ++k) {
    double d = at(t);
    if (d < 0.01) break;
    t -= std::max(0.9 * d, 0.01);
  }
  // Bracket the crossing, then bisect.
  double inside = t, outside = t;
  while (inside > 0 && at(inside) >= 0) inside -= 0.2;
  while (outside < reach && at(outside) < 0) outside += 0.2;
  for (int k = 0; k < 24; ++k) {
    double mid = 0.5 * (inside + outside);
    (at(mid) < 0 ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}

}  // namespace phonoscope::face
