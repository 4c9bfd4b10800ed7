#include "fitting/model_space.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace phonoscope::fitting {

using Eigen::Vector2d;

Vector2d Similarity::apply(const Vector2d& p) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return scale * Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + offset;
}

Similarity fitSimilarity(const std::vector<Vector2d>& from, const std::vector<Vector2d>& to,
                         const std::vector<double>& weights) {
  using C = std::complex<double>;
  auto weight = [&](size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double total = 0;
  C meanFrom, meanTo;
  for (size_t i = 0; i < from.size(); ++i) {
    total += weight(i);
    meanFrom += weight(i) * C(from[i].x(), from[i].y());
    meanTo += weight(i) * C(to[i].x(), to[i].y());
  }
  if (!(total > 0)) throw std::runtime_error("a similarity needs at least two points");
  meanFrom /= total;
  meanTo /= total;
  // z = sum w (b - mb) conj(a - ma) / sum w |a - ma|^2 is scale * e^(i angle).
  C cross;
  double spread = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    C a = C(from[i].x(), from[i].y()) - meanFrom, b = C(to[i].x(), to[i].y()) - meanTo;
    cross += weight(i) * b * std::conj(a);
    spread += weight(i) * std::norm(a);
  }
  if (!(spread > 1e-12 * total)) throw std::runtime_error("a similarity needs at least two distinct points");
  C z = cross / spread;
  C offset = meanTo - z * meanFrom;
  Similarity s;
  s.scale = std::abs(z);
  s.angle_rad = std::arg(z);
  s.offset = {offset.real(), offset.imag()};
  return s;
}

Similarity fitSimilarityRobust(const std::vector<Vector2d>& from, const std::vector<Vector2d>& to) {
  Similarity s = fitSimilarity(from, to);
  if (from.size() < 4) return s;  // too few points to tell an outlier
  std::vector<double> residual(from.size()), weights(from.size());
  for (int round = 0; round < 2; ++round) {
    for (size_t i = 0; i < from.size(); ++i) residual[i] = (s.apply(from[i]) - to[i]).norm();
    std::vector<double> sorted = residual;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    double c = 2.2 * sorted[sorted.size() / 2];
    if (!(c > 0)) return s;  // exact fit
    for (size_t i = 0; i < from.size(); ++i) weights[i] = 1 / (1 + std::pow(residual[i] / c, 2));
    s = fitSimilarity(from, to, weights);
  }
  return s;
}

namespace {

Vector2d flipY(const Vector2d& p) { return {p.x(), -p.y()}; }

std::string keyPlace(const std::string& origin, size_t index, int frame) {
  return origin + ": key " + std::to_string(index) + " (frame " + std::to_string(frame) + "): ";
}

// The key's mouth points the model has (rest: frontalRestPoints), aliases left out (they
// repeat canonical points).
keys::NamedPoints modelledPoints(const keys::MouthKey& key, const keys::NamedPoints& rest) {
  keys::NamedPoints out;
  for (const auto& [name, p] : key.points)
    if (rest.count(name)) out[name] = p;
  return out;
}

// Reference points named after rig landmarks, with the landmarks' frontal positions.
std::vector<std::pair<Vector2d, Vector2d>> landmarkPairs(const keys::MouthKey& key, const face::Rig& rig) {
  std::vector<std::pair<Vector2d, Vector2d>> pairs;
  for (const auto& [name, p] : key.reference) {
    auto it = rig.landmarks.find(name.substr(4));
    if (it != rig.landmarks.end()) pairs.push_back({flipY(p), it->second.head<2>()});
  }
  return pairs;
}

// Image -> model plane for one key: its head motion removed, then the neutral mouth's map.
struct KeyMap {
  Similarity head;  // image -> the neutral key's image (head motion removed)
  Similarity mouth; // flipped neutral image -> model plane
  Vector2d toModel(const Vector2d& p) const { return mouth.apply(flipY(head.apply(p))); }
};

Similarity fromPairs(const std::vector<std::pair<Vector2d, Vector2d>>& pairs, bool robust) {
  std::vector<Vector2d> from, to;
  for (const auto& [a, b] : pairs) from.push_back(a), to.push_back(b);
  return robust ? fitSimilarityRobust(from, to) : fitSimilarity(from, to);
}

ModelSpace landmarkSpace(const keys::KeySet& keys, const face::MouthModel& model) {
  const keys::NamedPoints rest = frontalRestPoints(model);
  ModelSpace space;
  space.mapping = Mapping::kLandmarks;
  for (const keys::MouthKey& key : keys.keys) {
    ModelKey out{key.frame, key.time_s, {}, {}, {}};
    auto pairs = landmarkPairs(key, model.rig());
    if (pairs.size() >= 2) {
      Similarity s = fromPairs(pairs, false);
      for (const auto& [name, p] : modelledPoints(key, rest)) out.points[name] = s.apply(flipY(p));
      double measureScale = keys.units == "mm" ? 1.0 : s.scale;
      if (key.width) out.width_mm = *key.width * measureScale;
      if (key.height) out.height_mm = *key.height * measureScale;
    } else if (keys.units == "mm") {
      out.width_mm = key.width;
      out.height_mm = key.height;
    }
    space.keys.push_back(std::move(out));
  }
  return space;
}

bool usesLandmarks(const keys::KeySet& keys, const face::Rig& rig, const keys::NamedPoints& rest) {
  bool any = false;
  for (const keys::MouthKey& key : keys.keys) {
    bool needsPlacing = !modelledPoints(key, rest).empty() || ((key.width || key.height) && keys.units != "mm");
    if (!needsPlacing) continue;
    if (landmarkPairs(key, rig).size() < 2) return false;
    any = true;
  }
  return any;
}

ModelSpace neutralSpace(const keys::KeySet& keys, const face::MouthModel& model, const ModelSpaceOptions& options,
                        const std::string& origin) {
  ModelSpace space;
  space.mapping = Mapping::kNeutral;
  const size_t n = findNeutralKey(keys, options, origin);
  const keys::MouthKey& neutral = keys.keys[n];
  space.neutral_frame = neutral.frame;
  const keys::NamedPoints rest = frontalRestPoints(model);
  const bool mm = keys.units == "mm";

  // The neutral mouth (lip points; the chin's place differs between faces) onto the rest mouth.
  KeyMap neutralMap;
  keys::NamedPoints neutralPoints = modelledPoints(neutral, rest);
  std::vector<Vector2d> from, to;
  for (const auto& [name, p] : neutralPoints)
    if (name != "jaw") from.push_back(flipY(p)), to.push_back(rest.at(name));
  if (from.size() >= 2) {
    try {
      neutralMap.mouth = fitSimilarity(from, to);
    } catch (const std::exception& e) {
      throw std::runtime_error(keyPlace(origin, n, neutral.frame) + "the neutral key's mouth points " +
                               "cannot place the model: " + e.what());
    }
  } else if (neutral.width && *neutral.width > 0 && neutralPoints.empty()) {
    neutralMap.mouth.scale = mm ? 1.0 : model.restWidth() / *neutral.width;
  } else if (!neutralPoints.empty() || !mm) {
    throw std::runtime_error(keyPlace(origin, n, neutral.frame) + "the neutral key needs at least two lip " +
                             "points (or a width) to carry the mouth into model space, it has " +
                             std::to_string(from.size()));
  }
  keys::NamedPoints neutralModel;
  for (const auto& [name, p] : neutralPoints) neutralModel[name] = neutralMap.toModel(p);
  const double neutralWidth = neutral.width ? *neutral.width : keys::mouthWidth(neutral).value_or(0);
  const double neutralHeight = neutral.height ? *neutral.height : keys::innerOpening(neutral).value_or(0);

  for (size_t i = 0; i < keys.keys.size(); ++i) {
    const keys::MouthKey& key = keys.keys[i];
    ModelKey out{key.frame, key.time_s, {}, {}, {}};
    KeyMap map = neutralMap;
    keys::NamedPoints points = modelledPoints(key, rest);
    if (neutral.reference.size() >= 2 && (!points.empty() || ((key.width || key.height) && !mm))) {
      std::vector<std::pair<Vector2d, Vector2d>> pairs;
      for (const auto& [name, p] : key.reference) {
        auto it = neutral.reference.find(name);
        if (it != neutral.reference.end()) pairs.push_back({p, it->second});
      }
      if (pairs.size() < 2)
        throw std::runtime_error(keyPlace(origin, i, key.frame) + "shares " + std::to_string(pairs.size()) +
                                 " reference point(s) with the neutral key (frame " +
                                 std::to_string(neutral.frame) + "); removing head motion needs 2");
      try {
        map.head = fromPairs(pairs, true);
      } catch (const std::exception& e) {
        throw std::runtime_error(keyPlace(origin, i, key.frame) + "reference points: " + e.what());
      }
    }
    for (const auto& [name, p] : points) {
      Vector2d q = map.toModel(p);
      auto base = neutralModel.find(name);
      if (options.relative_to_neutral && base != neutralModel.end())
        q = rest.at(name) + (q - base->second);
      out.points[name] = q;
    }
    if (mm) {
      out.width_mm = key.width;
      out.height_mm = key.height;
    } else {
      const double s = map.head.scale * map.mouth.scale;
      const bool relative = options.relative_to_neutral;
      if (key.width)
        out.width_mm = relative ? model.restWidth() + s * *key.width - neutralMap.mouth.scale * neutralWidth
                                : s * *key.width;
      if (key.height)
        out.height_mm = relative ? s * *key.height - neutralMap.mouth.scale * neutralHeight : s * *key.height;
    }
    space.keys.push_back(std::move(out));
  }
  return space;
}

}  // namespace

int modelPointIndex(const face::MouthModel& model, const std::string& key_point) {
  return keys::pointAliases().count(key_point) ? -1 : model.pointIndex(key_point);
}

keys::NamedPoints frontalRestPoints(const face::MouthModel& model) {
  std::vector<double> zero(model.parameterCount(), 0.0);
  std::vector<face::Vec3> control(model.controlCount()), points(model.pointNames().size());
  model.evaluate(zero.data(), control.data(), points.data());
  keys::NamedPoints out;
  for (const std::string& name : keys::mouthPointNames()) {
    const int index = modelPointIndex(model, name);
    if (index >= 0) out[name] = points[index].head<2>();
  }
  return out;
}

size_t findNeutralKey(const keys::KeySet& keys, const ModelSpaceOptions& options, const std::string& origin) {
  const auto choose = " (choose one with --neutral FRAME)";
  if (options.neutral_frame) {
    for (size_t i = 0; i < keys.keys.size(); ++i)
      if (keys.keys[i].frame == *options.neutral_frame) return i;
    throw std::runtime_error(origin + ": no key at frame " + std::to_string(*options.neutral_frame) +
                             " for the neutral key");
  }
  std::optional<size_t> best;
  double bestRatio = 0;
  for (size_t i = 0; i < keys.keys.size(); ++i) {
    auto width = keys::mouthWidth(keys.keys[i]), opening = keys::innerOpening(keys.keys[i]);
    if (!width || !opening || !(*width > 0)) continue;
    double ratio = std::max(*opening / *width, 0.0);
    if (ratio <= options.closed_opening) return i;
    if (!best || ratio < bestRatio) best = i, bestRatio = ratio;
  }
  if (!best)
    throw std::runtime_error(origin + ": no neutral key: no key has the mouth corners and inner lips " +
                             "(or a width and height) to find the closed mouth" + choose);
  if (bestRatio > options.max_neutral_opening) {
    const keys::MouthKey& key = keys.keys[*best];
    throw std::runtime_error(origin + ": no neutral (closed-mouth) key: the least open, key " +
                             std::to_string(*best) + " (frame " + std::to_string(key.frame) + "), opens " +
                             std::to_string(static_cast<int>(std::lround(100 * bestRatio))) +
                             "% of its width, more than " +
                             std::to_string(static_cast<int>(std::lround(100 * options.max_neutral_opening))) +
                             "%" + choose);
  }
  return *best;
}

ModelSpace toModelSpace(const keys::KeySet& keys, const face::MouthModel& model, const ModelSpaceOptions& options,
                        const std::string& origin) {
  const keys::NamedPoints rest = frontalRestPoints(model);
  bool onlyMillimetreMeasures = keys.units == "mm";
  for (const keys::MouthKey& key : keys.keys)
    if (!modelledPoints(key, rest).empty()) onlyMillimetreMeasures = false;
  if (onlyMillimetreMeasures) {
    ModelSpace space;
    space.mapping = Mapping::kMeasures;
    for (const keys::MouthKey& key : keys.keys) space.keys.push_back({key.frame, key.time_s, {}, key.width, key.height});
    return space;
  }
  if (!options.neutral_frame && usesLandmarks(keys, model.rig(), rest)) return landmarkSpace(keys, model);
  return neutralSpace(keys, model, options, origin);
}

keys::MouthKey modelMouthKey(const face::Rig& rig, const face::MouthMeasures& mouth, const face::Camera& camera) {
  keys::MouthKey key;
  const auto& known = keys::mouthPointNames();
  for (const auto& [name, p] : mouth.points)
    if (std::find(known.begin(), known.end(), name) != known.end()) key.points[name] = camera.project<double>(p);
  for (const char* name : {"nose_tip", "nose_base", "nasion", "eye_l", "eye_r"}) {
    auto it = rig.landmarks.find(name);
    if (it != rig.landmarks.end()) key.reference[std::string("ref_") + name] = camera.project<double>(it->second);
  }
  return key;
}

}  // namespace phonoscope::fitting
