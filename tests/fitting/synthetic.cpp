#include "synthetic.h"

namespace phonoscope::fitting::synthetic {

namespace {

const char* kReferenceLandmarks[] = {"nose_tip", "nose_base", "nasion", "eye_l", "eye_r"};

}  // namespace

keys::MouthKey key(const face::MouthModel& model, const face::Pose& pose, int frame, double fps,
             const KeyOptions& options, std::mt19937& rng) {
  std::vector<double> params = face::parameterVector(model.rig(), pose);
  std::vector<face::Vec3> control(model.controlCount()), points(model.pointNames().size());
  model.evaluate(params.data(), control.data(), points.data());
  std::normal_distribution<double> noise(0.0, options.noise_px);
  auto image = [&](const face::Vec3& p) {
    Eigen::Vector2d q = options.head.apply(options.camera.project<double>(p));
    return Eigen::Vector2d(q.x() + noise(rng), q.y() + noise(rng));
  };
  keys::MouthKey key;
  key.frame = frame;
  key.time_s = frame / fps;
  std::vector<std::string> names = options.points;
  if (names.empty())
    for (const std::string& name : keys::mouthPointNames())
      if (modelPointIndex(model, name) >= 0) names.push_back(name);
  for (const std::string& name : names) key.points[name] = image(points[modelPointIndex(model, name)]);
  int n = 0;
  for (const char* landmark : kReferenceLandmarks) {
    const face::Vec3& p = model.rig().landmarks.at(landmark);
    if (options.references == References::kLandmarks) key.reference[std::string("ref_") + landmark] = image(p);
    if (options.references == References::kAnonymous) key.reference["ref_" + std::to_string(n++)] = image(p);
  }
  keys::deriveAliases(key);
  return key;
}

keys::KeySet keySet(const face::MouthModel& model, const std::vector<face::Pose>& poses, const KeyOptions& options,
              std::mt19937& rng, int step, double fps) {
  keys::KeySet set;
  set.fps = fps;
  set.image_width = 360;
  set.image_height = 288;
  set.source = "synthetic";
  for (size_t i = 0; i < poses.size(); ++i)
    set.keys.push_back(key(model, poses[i], static_cast<int>(i) * step, fps, options, rng));
  return set;
}

face::Pose randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> jaw(0.0, 0.7), muscle(0.0, 0.6);
  face::Pose pose;
  for (const std::string& name : face::mouthParameters()) pose[name] = name == "jaw" ? jaw(rng) : muscle(rng);
  return pose;
}

std::vector<double> tensionVector(const face::Pose& pose) {
  std::vector<double> t;
  for (const std::string& name : face::mouthParameters()) {
    auto it = pose.find(name);
    t.push_back(it == pose.end() ? 0.0 : it->second);
  }
  return t;
}

}  // namespace phonoscope::fitting::synthetic
