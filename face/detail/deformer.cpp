#include "face/detail/deformer.h"

#include <map>

namespace phonoscope::face {

namespace {

std::vector<unsigned> muscled(const std::vector<double>& share) {
  std::vector<unsigned> out;
  for (unsigned v = 0; v < share.size(); ++v)
    if (share[v] > 0) out.push_back(v);
  return out;
}

template <class T>
std::vector<T> pick(const std::vector<T>& all, const std::vector<unsigned>& subset) {
  std::vector<T> out;
  for (unsigned v : subset) out.push_back(all[v]);
  return out;
}

}  // namespace

double jawWeight(const Rig& rig, const Vec3& p) {
  const Jaw& jaw = rig.jaw;
  const Vec3& joint = p.x() >= 0 ? jaw.joint_l : jaw.joint_r;
  const Vec3& corner = rig.lips.control[p.x() >= 0 ? rig.corner_l : rig.corner_r];
  // Height of the jaw line at the point's depth: the lip line in front of the corner,
  // rising linearly to the joint behind it.
  double t = std::clamp((corner.z() - p.z()) / (corner.z() - joint.z()), 0.0, 1.0);
  double lineY = corner.y() + t * (joint.y() - corner.y());
  double below = lineY - p.y();
  double w = smoothstep(-jaw.blend_mm, jaw.blend_mm, below);
  w *= 1 - smoothstep(jaw.chin_y - 12, jaw.chin_y - 35, p.y());   // the neck stays
  w *= smoothstep(joint.z() - 5, joint.z() + 10, p.z());           // behind the joints
  return w;
}

double protrusionWeight(const Rig& rig, const Vec3& p) {
  const Protrusion& pr = rig.protrusion;
  double dx = (p.x() - pr.centre.x()) / pr.radius_x, dy = (p.y() - pr.centre.y()) / pr.radius_y;
  double front = smoothstep(pr.centre.z() - 30, pr.centre.z() - 10, p.z());
  return std::exp(-(dx * dx + dy * dy)) * front;
}

Rig jawOnly(const Rig& rig) {
  Rig r = rig;
  r.linear.clear(), r.sphincters.clear(), r.sheets.clear();
  return r;
}

std::vector<Vec3> restPositions(const TriangleMesh& mesh) {
  std::vector<Vec3> out;
  for (const glm::vec3& p : mesh.positions) out.emplace_back(p.x, p.y, p.z);
  return out;
}

Deformer::Deformer(const Rig& rig, std::vector<Vec3> rest, std::vector<double> jaw_weight,
                   std::vector<double> protrusion_weight)
    : rest_(std::move(rest)),
      jaw_weight_(std::move(jaw_weight)),
      protrusion_weight_(std::move(protrusion_weight)) {
  std::vector<std::string> names = rig.parameters();
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) index[names[i]] = i;
  auto add = [&](const std::string& parameter, auto influenceOf, const auto& muscle) {
    int k = index.at(parameter);
    for (int i = 0; i < size(); ++i) {
      Influence f = influenceOf(muscle, rest_[i]);
      if (f.gain > 0) entries_.push_back({i, k, f});
    }
  };
  for (const auto& m : rig.linear) add(m.parameter, linearInfluence, m);
  for (const auto& m : rig.sphincters) add(m.parameter, sphincterInfluence, m);
  for (const auto& m : rig.sheets) add(m.parameter, sheetInfluence, m);
  std::stable_sort(entries_.begin(), entries_.end(),
                   [](const Entry& a, const Entry& b) { return a.point < b.point; });
  pivot_ = rig.jaw.joint_r;
  axis_ = (rig.jaw.joint_l - rig.jaw.joint_r).normalized();
  max_rad_ = rig.jaw.max_deg * M_PI / 180;
}

BlendedDeformer::BlendedDeformer(const Rig& rig, const std::vector<Vec3>& rest, const RigWeights& weights)
    : muscled_(muscled(weights.muscle_share)),
      share_(weights.muscle_share),
      rig_(rig, pick(rest, muscled_), pick(weights.jaw, muscled_), pick(weights.protrusion, muscled_)),
      jaw_(jawOnly(rig), rest, weights.jaw, weights.protrusion) {}

std::vector<Vec3> BlendedDeformer::deform(const double* params, double protrusion) const {
  std::vector<Vec3> out(jaw_.size()), moved(rig_.size());
  jaw_.deform(params, out.data());
  rig_.deform(params, moved.data());
  for (size_t i = 0; i < muscled_.size(); ++i) {
    const unsigned v = muscled_[i];
    out[v] += share_[v] * (moved[i] - out[v]);
  }
  jaw_.protrude(protrusion, out.data());
  return out;
}

}  // namespace phonoscope::face
