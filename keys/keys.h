// Traced mouth keys (SPEC 3): the mouth on chosen video frames as named 2D points, plus
// reference points that do not move with speech (eyes, nose) to remove head motion, or
// bare measures (width, height). One JSON file format holds them; importers bring the
// layouts users already have (dlib 68 points, Brooke & Summerfield's 12, bare measures,
// a plain CSV) into the same names. Point sets may be partial: the fit uses what is there.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phonoscope::keys {

using NamedPoints = std::map<std::string, Eigen::Vector2d>;

// One key: a video frame's mouth. Image coordinates (x right, y down) in KeySet::units.
struct MouthKey {
  int frame = 0;                        // video frame number, counted from 0
  double time_s = 0.0;                  // frame / fps
  NamedPoints points;                   // mouth points: see mouthPointNames()
  NamedPoints reference;                // points that do not move with speech: ref_*
  std::optional<double> width, height;  // bare measures: mouth width, inner opening height
};

struct KeySet {
  double fps = 25.0;                          // frame rate of the frame numbers
  int image_width = 0, image_height = 0;      // pixels; required for "px", optional for "mm"
  std::string units = "px";                   // "px" or "mm", for points and measures
  std::string source;                         // what the keys came from (informational)
  std::vector<MouthKey> keys;                 // in increasing frame order
};

// The mouth point names the format knows: outer_0..outer_11 (dlib 48-59; outer_0 is the
// subject's right mouth corner, image left), inner_0..inner_7 (dlib 60-67), the aliases
// below, `jaw` (chin tip: dlib 8, Brooke & Summerfield point 1) and the Brooke &
// Summerfield lower-margin corners outer_lower_corner_{r,l}, inner_lower_corner_{r,l}.
const std::vector<std::string>& mouthPointNames();

// Alias -> canonical name: corner_r = outer_0, corner_l = outer_6, upper_outer_mid =
// outer_3, lower_outer_mid = outer_9, upper_inner_mid = inner_2, lower_inner_mid = inner_6.
const std::map<std::string, std::string>& pointAliases();

// Name order for writing: digits compare as numbers (outer_2 before outer_10).
bool naturalLess(const std::string& a, const std::string& b);

// Fills in whichever of an alias and its canonical point is missing.
void deriveAliases(MouthKey& key);

// The largest coordinate, measure or image side a keys file may hold: 1,000,000 (px or mm);
// frames run from 0 to common::kMaxFrames - 1.
inline constexpr double kMaxCoordinate = 1e6;

// Throws std::runtime_error "origin: key N (frame F): problem" for: non-finite
// coordinates or measures, coordinates, measures or frames past the limits above, frames out of order or duplicated, a time that is not
// frame / fps, unknown point names, reference names without the ref_ prefix, an alias
// that disagrees with its canonical point, a key with neither points nor measures;
// "origin: problem" for a non-positive frame rate or image size, or unknown units.
void validateKeys(const KeySet& keys, const std::string& origin);

// The JSON form (format "phonoscope-keys", version 1; see README). Aliases are written
// only where their canonical point is absent, and derived again on reading.
nlohmann::json keysToJson(const KeySet& keys);
KeySet keysFromJson(const nlohmann::json& json, const std::string& origin);  // validated
std::string keysJsonText(const KeySet& keys);                                // validated

// ---- Importers: each returns keys in the names above (keys_<layout>.cpp) ----

// dlib's 68-point layout (keys_dlib68.cpp): 48-59 outer lip, 60-67 inner lip, 8 the chin
// tip (`jaw`); 27-35 nose -> ref_nose_0..8 and 36-47 eyes -> ref_eye_0..11 are reference.
// The jaw line (0-7, 9-16) and brows (17-26) are not kept ("" from dlib68PointName).
std::string dlib68PointName(int index);  // throws for an index outside 0..67
MouthKey keyFromDlib68(int frame, double time_s, const std::map<int, Eigen::Vector2d>& points);

// Brooke & Summerfield's 12 articulatory points (thesis 5.5.2), marked on one side of the
// mouth (keys_brooke.cpp): 1 jaw extremity, 2 centre of the upper outer margin, 3 tip of
// Cupid's bow, 4 intermediate upper outer, 5 corner of the upper outer margin, 6 centre of
// the lower outer margin, 7 intermediate lower outer, 8 corner of the lower outer margin,
// 9 / 10 centre of the upper / lower inner margin, 11 / 12 corner of the upper / lower
// inner margin. Their three reference marks: nose, temple, cheek.
enum class Side { kRight, kLeft };  // the subject's side the points were marked on
std::string brookeSummerfieldPointName(int number, Side side);  // throws outside 1..12
std::string brookeSummerfieldReferenceName(const std::string& mark, Side side);  // nose|temple|cheek
MouthKey keyFromBrookeSummerfield(int frame, double time_s,
                                  const std::map<int, Eigen::Vector2d>& points,
                                  const std::map<std::string, Eigen::Vector2d>& marks,
                                  Side side = Side::kRight);

// Bare measures, as in Fromkin's data (keys_measures.cpp): width and inner opening height.
MouthKey keyFromMeasures(int frame, double time_s, double width, double height);
// Mouth width: the width measure, else the corner-to-corner distance.
std::optional<double> mouthWidth(const MouthKey& key);
// Inner opening height: the height measure, else the mean distance of the inner-lip
// pairs (inner_1/7, inner_2/6, inner_3/5) across the corner axis, signed (negative when
// the traced lips overlap).
std::optional<double> innerOpening(const MouthKey& key);

// The plain CSV of the same keys (keys_csv.cpp). Optional leading "# name: value" lines
// give fps, image_width, image_height, units, source; then a header row with `frame`,
// optional `time_s`, optional `width`, `height` (or width_mm/height_mm, width_px/
// height_px, which set the units) and point columns NAME_x, NAME_y, where NAME is a
// point name of this format, a ref_* name, dlib_N (dlib 68 index N) or bs_N / bs_ref_MARK
// (Brooke & Summerfield number N or mark, on the side given by "# bs_side: right|left").
// Empty cells are missing points. Options fill what the comment lines do not say.
struct CsvOptions {
  double fps = 0.0;                        // 0: must come from "# fps:"
  int image_width = 0, image_height = 0;   // 0: from "# image_width:" / "# image_height:"
  std::string units;                       // empty: from the file, else "px"
};
KeySet keysFromCsv(const std::string& text, const std::string& origin,
                   const CsvOptions& options = {});  // validated
std::string keysCsvText(const KeySet& keys);         // validated; canonical names

// Reads a keys file: JSON (first non-blank character '{') or CSV. Throws "path: problem"
// for a missing, unreadable or malformed file.
KeySet readKeysFile(const std::string& path, const CsvOptions& csv = {});

}  // namespace phonoscope::keys
