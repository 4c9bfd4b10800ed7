#include "face/pose.h"

#include <stdexcept>

namespace phonoscope::face {

const std::vector<std::string>& mouthParameters() {
  static const std::vector<std::string> names = {
      "jaw",                "orbicularis_oris",   "zygomatic_major_l", "zygomatic_major_r",
      "depressor_anguli_l", "depressor_anguli_r", "risorius_l",        "risorius_r"};
  return names;
}

const std::vector<std::string>& expressionNames() {
  static const std::vector<std::string> names = {"happy", "sad",  "angry",
                                                 "surprise", "fear", "disgust"};
  return names;
}

// The six universal expressions posed with the muscles Waters names for them (thesis
// 4.6, after Ekman and Friesen's action units).
Pose expressionPose(const std::string& name) {
  auto both = [](Pose& p, const std::string& muscle, double t) {
    p[muscle + "_l"] = t;
    p[muscle + "_r"] = t;
  };
  Pose p;
  if (name == "happy") {
    both(p, "zygomatic_major", 0.9);
    both(p, "risorius", 0.2);
    p["jaw"] = 0.1;
  } else if (name == "sad") {
    both(p, "depressor_anguli", 0.8);
    both(p, "frontalis_inner", 0.6);
    both(p, "corrugator", 0.4);
    p["mentalis"] = 0.4;
  } else if (name == "angry") {
    both(p, "corrugator", 0.9);
    both(p, "levator_labii", 0.4);
    p["orbicularis_oris"] = 0.5;
  } else if (name == "surprise") {
    both(p, "frontalis_inner", 0.9);
    both(p, "frontalis_outer", 0.9);
    p["jaw"] = 0.45;
  } else if (name == "fear") {
    both(p, "frontalis_inner", 0.8);
    both(p, "corrugator", 0.3);
    both(p, "risorius", 0.7);
    p["jaw"] = 0.15;
  } else if (name == "disgust") {
    both(p, "levator_labii", 0.9);
    both(p, "corrugator", 0.3);
    both(p, "depressor_labii", 0.4);
    p["mentalis"] = 0.5;
  } else {
    throw std::runtime_error("unknown expression '" + name +
                             "' (happy, sad, angry, surprise, fear, disgust)");
  }
  return p;
}

}  // namespace phonoscope::face
