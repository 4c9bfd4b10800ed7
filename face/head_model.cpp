#include "face/head_model.h"

#include "face/cavity.h"
#include "face/eyes_brows.h"
#include "face/teeth.h"

#include <algorithm>
#include <stdexcept>

namespace phonoscope::face {

namespace {

std::vector<Vec3> restOf(const TriangleMesh& mesh, const std::vector<unsigned>* subset = nullptr) {
  std::vector<Vec3> out;
  auto add = [&](unsigned v) {
    const auto& p = mesh.positions[v];
    out.emplace_back(p.x, p.y, p.z);
  };
  if (subset)
    for (unsigned v : *subset) add(v);
  else
    for (unsigned v = 0; v < mesh.positions.size(); ++v) add(v);
  return out;
}

template <class T>
std::vector<T> pick(const std::vector<T>& all, const std::vector<unsigned>& subset) {
  std::vector<T> out;
  for (unsigned v : subset) out.push_back(all[v]);
  return out;
}

// The rig without muscles: the jaw alone.
Rig jawOnly(const Rig& rig) {
  Rig r = rig;
  r.linear.clear(), r.sphincters.clear(), r.sheets.clear();
  return r;
}

int parameterIndex(const Rig& rig, const std::string& name) {
  auto names = rig.parameters();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

HeadRigging::HeadRigging(const Head& head, const Rig& rig)
    : lips(rig, rig.lips.control, rig.lip_jaw_weight, rig.lip_protrusion_weight),
      skin(rig, restOf(head.skin, &head.skin_muscled), pick(head.skin_jaw_weight, head.skin_muscled),
           pick(head.skin_protrusion_weight, head.skin_muscled)),
      skin_jaw(jawOnly(rig), restOf(head.skin), head.skin_jaw_weight, head.skin_protrusion_weight),
      cavity(rig, restOf(head.cavity), head.cavity_jaw_weight, head.cavity_protrusion_weight),
      cavity_jaw(jawOnly(rig), restOf(head.cavity), head.cavity_jaw_weight, head.cavity_protrusion_weight),
      lower_teeth(jawOnly(rig), restOf(head.lower_teeth),
                  std::vector<double>(head.lower_teeth.positions.size(), 1.0),
                  std::vector<double>(head.lower_teeth.positions.size(), 0.0)),
      brows(rig, restOf(head.brows), std::vector<double>(head.brows.positions.size(), 0.0),
            std::vector<double>(head.brows.positions.size(), 0.0)),
      rest_width((rig.lips.control[rig.corner_l] - rig.lips.control[rig.corner_r]).norm()),
      blink(parameterIndex(rig, "blink")),
      pupil(parameterIndex(rig, "pupil")),
      parameters(rig.parameters()),
      lip_patches_(rig.lips) {
  tessellation(PoseOptions{}.lip_samples);
}

std::shared_ptr<const LipTessellation> HeadRigging::tessellation(int n) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& kept = tessellations_[n];
  if (!kept) kept = std::make_shared<const LipTessellation>(lip_patches_, n);
  return kept;
}

namespace {

// The cavity just behind the lips moves with the skin in front of it: its rings that follow
// the muscles take the jaw and protrusion weights of the nearest face skin seen from the
// front, fading to the bag's own (upper 0, lower 1) where the muscles let go.
void followSkin(Head& head) {
  const auto& skin = head.skin.positions;
  std::vector<unsigned> face;
  for (unsigned v = 0; v < skin.size(); ++v)
    if (skin[v].z > -25 && std::abs(skin[v].y) < 40 && std::abs(skin[v].x) < 45) face.push_back(v);
  for (size_t i = 0; i < head.cavity.positions.size(); ++i) {
    const double share = head.cavity_muscle_share[i];
    if (share <= 0) continue;
    const glm::vec3& p = head.cavity.positions[i];
    unsigned nearest = face.front();
    float best = 1e30f;
    for (unsigned v : face) {
      float dx = skin[v].x - p.x, dy = skin[v].y - p.y;
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, nearest = v;
    }
    double& jaw = head.cavity_jaw_weight[i];
    jaw += share * (head.skin_jaw_weight[nearest] - jaw);
    double& protrusion = head.cavity_protrusion_weight[i];
    protrusion += share * (head.skin_protrusion_weight[nearest] - protrusion);
  }
}

}  // namespace

void bindHead(Head& head, const Rig& rig) { head.rigging = std::make_shared<const HeadRigging>(head, rig); }

Head buildHead(const HeadOptions& options, const Rig& rig) {
  HeadShape shape(options.proportions);
  Skin skin = buildSkin(shape, options, rig);
  Head head;
  head.brows = buildBrows(skin);
  head.skin = std::move(skin.mesh);
  head.mouth_ring = std::move(skin.mouth_ring);
  head.ring_samples = skin.ring_samples;
  head.ring_forward = skin.ring_forward;
  head.skin_ring_triangle = std::move(skin.ring_triangle);
  head.mouth_band = std::move(skin.mouth_band);
  head.band_forward = skin.band_forward;
  head.eyes = std::move(skin.eyes);
  head.skin_jaw_weight = std::move(skin.jaw_weight);
  head.skin_protrusion_weight = std::move(skin.protrusion_weight);
  head.skin_muscle_share = std::move(skin.muscle_share);
  head.skin_muscled = std::move(skin.muscled);
  Teeth teeth = buildTeeth(rig);
  head.upper_teeth = std::move(teeth.upper);
  head.lower_teeth = std::move(teeth.lower);
  Cavity cavity = buildCavity(rig, head.ring_samples);
  head.cavity = std::move(cavity.mesh);
  head.cavity_ring = std::move(cavity.ring);
  head.cavity_ring_forward = cavity.ring_forward;
  head.cavity_band = std::move(cavity.band);
  head.cavity_band_forward = cavity.band_forward;
  head.cavity_front_triangles = cavity.front_triangles;
  head.cavity_jaw_weight = std::move(cavity.jaw_weight);
  head.cavity_protrusion_weight = std::move(cavity.protrusion_weight);
  head.cavity_muscle_share = std::move(cavity.muscle_share);
  followSkin(head);
  const Vec3 &l = head.eyes[0].centre, &r = head.eyes[1].centre;
  head.eye_centre_l = glm::vec3(l.x(), l.y(), l.z());
  head.eye_centre_r = glm::vec3(r.x(), r.y(), r.z());
  head.eye_radius = static_cast<float>(shape.eyeRadius());
  head.landmarks = shape.landmarks();
  bindHead(head, rig);
  return head;
}

FaceModel makeFace(const HeadOptions& options) {
  const HeadProportions standard;
  const HeadProportions& p = options.proportions;
  Rig rig = defaultRig();
  if (p.face_width != standard.face_width || p.face_length != standard.face_length ||
      p.nose_size != standard.nose_size)
    rig = placeRig(rig, HeadShape(p).landmarks());
  return {buildHead(options, rig), rig};
}

}  // namespace phonoscope::face
