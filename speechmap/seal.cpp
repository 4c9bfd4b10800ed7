#include "speechmap/seal.h"

#include "common/frames.h"
#include "face/measurements.h"

#include <algorithm>

namespace phonoscope::speechmap {
namespace {

double openingOf(const face::Pose& pose, const face::MouthModel& model) {
  return face::measureMouth(model, pose).height_mm;
}

// `pose` with the named tensions scaled by `keep` (0..1), the others as they are.
face::Pose scaled(const face::Pose& pose, double keep, bool jaw_only) {
  face::Pose out = pose;
  for (auto& [name, value] : out)
    if (name == "jaw" || (!jaw_only && name != "lower_lip_tuck")) value *= keep;
  return out;
}

// The largest share `keep` of the tensions that still leaves the mouth sealed, by bisection.
face::Pose sealWith(const face::Pose& pose, const face::MouthModel& model, bool jaw_only) {
  double lo = 0, hi = 1;  // sealed at lo (assumed), open at hi
  for (int i = 0; i < 20; ++i) {
    const double mid = (lo + hi) / 2;
    (openingOf(scaled(pose, mid, jaw_only), model) <= kSealedMm ? lo : hi) = mid;
  }
  return scaled(pose, lo, jaw_only);
}

bool sealedAt(const FrameTracks& tracks, int frame, const face::MouthModel& model) {
  return openingOf(snapshot(tracks, frame), model) <= kSealedMm;
}

}  // namespace

bool isBilabial(const std::string& phone) {
  return phone == "M" || phone == "B" || phone == "P" || phone == "rhubarb:A";  // Rhubarb's A: closed lips
}

std::vector<int> bilabialFrames(const std::vector<PhoneInterval>& phones, double fps) {
  std::vector<int> frames;
  for (const PhoneInterval& p : phones)
    if (isBilabial(p.phone)) frames.push_back(common::frameAt(0.5 * (p.start_s + p.end_s), fps));
  return frames;
}

std::vector<int> closuresOf(const std::vector<int>& frames, const std::vector<double>& opening_mm, double margin_mm) {
  // The dips: frames no more open than either neighbour and less open than one of them.
  std::vector<std::size_t> dips;
  for (std::size_t i = 1; i + 1 < opening_mm.size(); ++i)
    if (opening_mm[i] <= opening_mm[i - 1] && opening_mm[i] <= opening_mm[i + 1] &&
        opening_mm[i] < std::max(opening_mm[i - 1], opening_mm[i + 1]))
      dips.push_back(i);
  std::vector<int> out;
  if (dips.empty()) return out;
  double closed = opening_mm[dips.front()];
  for (std::size_t i : dips) closed = std::min(closed, opening_mm[i]);
  const double widest = *std::max_element(opening_mm.begin(), opening_mm.end());
  const double threshold = closed + std::max(margin_mm, 0.25 * (widest - closed));
  for (std::size_t i : dips)
    if (opening_mm[i] <= threshold) out.push_back(frames[i]);
  return out;
}

face::Pose sealedPose(const face::Pose& pose, const face::MouthModel& model) {
  if (openingOf(pose, model) <= kSealedMm) return pose;
  const face::Pose jaw = sealWith(pose, model, true);
  if (openingOf(jaw, model) <= kSealedMm) return jaw;
  return sealWith(scaled(pose, 0, true), model, false);
}

void sealLips(FrameTracks& tracks, const std::vector<int>& frames, const face::MouthModel& model, int tolerance) {
  for (int f : frames) {
    if (f < 0 || f >= tracks.frame_count) continue;
    bool sealed = false;
    for (int g = std::max(0, f - tolerance); g <= std::min(tracks.frame_count - 1, f + tolerance) && !sealed; ++g)
      sealed = sealedAt(tracks, g, model);
    if (sealed) continue;
    for (const auto& [name, tension] : sealedPose(snapshot(tracks, f), model)) tracks.tracks[name][f] = tension;
  }
}

}  // namespace phonoscope::speechmap
