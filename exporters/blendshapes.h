// Standard blendshape sets driven from the muscle model (SPEC 9), so that rigs built for
// them play Phonoscope's sync: Apple ARKit's 52 (ARFaceAnchor.BlendShapeLocation, the set
// Live Link Face records and MetaHuman, Ready Player Me and VRM avatars carry) and the 15
// Oculus (Meta) Lipsync visemes of Unity and Unreal avatars.
//
// ARKit weights are solved per frame from what the model's mouth does, not looked up: a
// blendshape basis is built once from the model itself, each mouth shape a target pose of
// its mouth points (the 12 outer and 8 inner lip points and the chin, face::measureMouth's),
// and each frame's weights are the bounded least-squares fit (every weight in 0..1) of
// rest + sum_i w_i (shape_i - rest) to the frame's posed points. The shapes it uses are
// chosen first by the same fit with a cost of 20 mm² per unit of weight (sum_i w_i), so that
// a shape enters only where it takes more than that off the squared error; their weights
// are then fitted without the cost (no shrinkage: a pose that is one shape gets its weight).
// So the jaw's arc, which no linear jawOpen follows, is not made up with small amounts of
// lowerDown and frown (without the choice, jaw 0.5 gives jawOpen 0.48 and mouthLowerDown
// 0.40 a side at 1.11 mm RMS, instead of jawOpen 0.5 and little else). The basis:
//   jawOpen              the model at jaw 1
//   mouthClose           lips together with the jaw open: the lips of the jaw-open mouth
//                        moved to meet half way down the jaw's drop (the chin stays), minus
//                        jawOpen's own lips, as ARKit's mouthClose is used on top of jawOpen
//   mouthFunnel          orbicularis_oris 1 with the jaw at 0.3, minus the jaw at 0.3: the
//                        open, rounded lips of /oo/ (the jaw's own opening taken out)
//   mouthPucker          orbicularis_oris 1 with the jaw closed: pursed lips
//   mouthSmileLeft/Right zygomatic_major_l/r 1
//   mouthFrownLeft/Right depressor_anguli_l/r 1
//   mouthStretchLeft/Right risorius_l/r 1
//   mouthUpperUpLeft/Right levator_labii_l/r 1
//   mouthLowerDownLeft/Right depressor_labii_l/r 1
//   mouthShrugLower      mentalis 1
//   mouthRollLower/Upper the lip's red turned in: its outer points (corners excluded) 70 %
//                        of the way to the inner lip line at rest, and 2 mm back
// ARKit's Left is the face's own left, as the model's _l. The shapes the model has no
// mechanism for (jawForward, jawLeft/Right, mouthLeft/Right, mouthDimple, mouthPress,
// mouthShrugUpper, cheekPuff, tongueOut) stay 0. Outside the mouth the weights are the
// face's own parameters where the rig has them: eyeBlinkLeft/Right = blink,
// browDownLeft/Right = corrugator_l/r, browInnerUp = the mean of frontalis_inner_l/r,
// browOuterUpLeft/Right = frontalis_outer_l/r, noseSneerLeft/Right = levator_labii_l/r
// (levator labii superioris alaeque nasi); the other eye, cheek and gaze shapes are 0.
#pragma once

#include "face/measurements.h"
#include "face/pose.h"
#include "speechmap/visemes.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace phonoscope::exporters {

inline constexpr int kArkitCount = 52;

// The 52 ARKit names (camelCase, as ARKit and glTF avatars spell them) in Live Link Face's
// column order.
const std::vector<std::string>& arkitNames();

// One frame's ARKit weights (arkitNames() order) and the fit's error: the RMS distance in
// mm between the blended mouth points and the model's.
struct ArkitFrame {
  std::array<double, kArkitCount> weights{};
  double fit_rms_mm = 0;
};

// An ARKit shape of the basis: its name and its displacement of each mouth point from rest.
struct ArkitShape {
  std::string name;
  std::vector<face::Vec3> displacement_mm;  // mouthPointNames() order
  face::Pose pose;  // the model pose it is made from; empty for the shapes made on the
                    // points (mouthClose, mouthRollLower, mouthRollUpper)
  face::Pose base;  // subtracted from pose's shape (mouthFunnel: the jaw at 0.3); may be empty
};

class ArkitSolver {
 public:
  explicit ArkitSolver(const face::MouthModel& model);

  // outer_0..outer_11, inner_0..inner_7, jaw: the points fitted.
  static const std::vector<std::string>& mouthPointNames();
  const std::vector<ArkitShape>& basis() const { return basis_; }

  // The model's mouth points for `pose` (mouthPointNames() order).
  std::vector<face::Vec3> mouthPoints(const face::Pose& pose) const;
  // The weights of one pose of the face (its tensions, SPEC 2.1).
  ArkitFrame solve(const face::Pose& pose) const;
  // The mouth points the basis gives for ARKit weights (arkitNames() order): rest plus the
  // weighted displacements.
  std::vector<face::Vec3> blend(const std::array<double, kArkitCount>& weights) const;

 private:
  // The fit without the cost over the shapes `chosen` uses (c: A'd).
  Eigen::VectorXd refitted(const Eigen::VectorXd& chosen, const Eigen::VectorXd& c) const;

  face::MouthModel model_;
  std::vector<int> points_;           // mouthPointNames()' indices among the model's points
  std::vector<face::Vec3> rest_;
  std::vector<ArkitShape> basis_;
  std::vector<int> slots_;            // each basis shape's index in arkitNames()
  Eigen::MatrixXd displacements_;     // 3 x points rows, one column per basis shape
  Eigen::MatrixXd normal_;            // displacements' normal matrix
};

// ---- Oculus visemes ------------------------------------------------------------------------

inline constexpr int kVisemeCount = 15;

// sil PP FF TH DD kk CH SS nn RR aa E ih oh ou, as OVRLipSync orders them.
const std::vector<std::string>& ovrVisemeNames();

// Each frame's viseme weights (a soft assignment summing to 1): every viseme stands for a
// class of the viseme table (sil rest, PP closed, FF fv, TH th, DD teeth, kk back, CH sh,
// SS teeth, nn l, RR r, aa open, E open_mid, ih spread, oh round_open, ou rounded), whose
// preset measured through the model is the viseme's mouth (opening, width, protrusion).
// A frame's weight on a viseme falls off as a Gaussian of the distance between its mouth
// and the viseme's (opening in steps of 1.5 mm, width of 2.5 mm, protrusion of 1 mm); a
// viseme hint (the tracks' per-frame class) keeps its visemes' weights and scales the
// others by 0.02: the lips alone cannot tell t from s from k, the hint can (DD and SS both
// stand for the teeth class, where the table puts t d s z n; nn for its l class).
class VisemeWeigher {
 public:
  VisemeWeigher(const face::MouthModel& model, const speechmap::VisemeTable& table);
  // Throws for a hint the table does not know; an empty hint is no hint.
  std::array<double, kVisemeCount> weigh(const face::MouthMeasures& mouth, const std::string& hint) const;

 private:
  const speechmap::VisemeTable& table_;
  double rest_width_;
  std::array<face::MouthMeasures, kVisemeCount> prototypes_;
};

}  // namespace phonoscope::exporters
