// Visemes (SPEC 6): phones map to viseme classes (rest, closed /m b p/, rounded /o u w/,
// /f v/, open /a e i/, teeth /s t z d n/, /l/, /th/, ...), each class to a preset of mouth
// tensions. The table is data, corpora/visemes.json, embedded at build time; a user's own
// table of the same form can replace it.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct VisemeClass {
  double dominance = 1.0;                 // Cohen & Massaro dominance magnitude (alpha), > 0
  std::map<std::string, double> tensions; // parameter -> 0..1; absent parameters are 0
};

// How a table's shapes are timed and scaled: the animator's rules, as the table was made
// (a learned table learns them: speechmap/learn.h). Shown in JSON as "timing".
struct VisemeTiming {
  double lead_s = 0.04;         // shapes lead the sound by this (a frame at 25 fps)
  int min_closed_frames = 2;    // a closed mouth (/m b p/) is held this many frames at least
  double articulation = 1.0;    // every shape scaled toward rest by this
  bool coarticulation = false;  // Cohen & Massaro dominance blending instead of plain keys
  double anticipation_per_s = 12.0, carryover_per_s = 18.0;  // the dominance rates
  // Emphasis from the sound: a vowel's shape is scaled (toward rest or past its preset) by
  // 1 + loudness_gain (o - median o) + duration_gain (d - median d) / 1 s, clamped to
  // 0.5..1.5, o being the sound's opening estimate (audio/) at the vowel's loudest frame and d
  // its duration, medians over the dialogue's vowels. 0, 0: every vowel as its preset.
  double loudness_gain = 0, duration_gain = 0;
};

struct VisemeTable {
  std::string about;                            // where the table comes from
  VisemeTiming timing;
  std::vector<std::string> parameters;          // the mouth parameters the presets drive
  std::map<std::string, VisemeClass> classes;   // by class name; "rest" is always present
  std::map<std::string, std::string> phones;    // ARPAbet phone (no stress digit) -> class
  std::map<std::string, std::string> rhubarb;   // Rhubarb shape letter -> class

  // The class of a phone label: ARPAbet (any case, stress digits dropped), "rhubarb:A",
  // or a class name itself; empty when the table does not know it.
  std::string classOf(const std::string& phone) const;
  // Every parameter's tension in a class (0 where the preset is silent).
  std::map<std::string, double> preset(const std::string& class_name) const;
};

// Parses and validates a table (JSON, the form of corpora/visemes.json): classes hold
// known parameters with tensions in 0..1, every phone and shape names a class, "rest"
// exists. Throws std::runtime_error "name: problem".
VisemeTable parseVisemeTable(const std::string& json_text, const std::string& name);
VisemeTable readVisemeTable(const std::string& path);
const VisemeTable& defaultVisemeTable();  // the embedded corpora/visemes.json
// The table as JSON (the form parseVisemeTable reads; tensions rounded to 1e-3).
std::string formatVisemeTable(const VisemeTable& table);

// The distinct labels among `phones` that the table cannot map, in first-seen order.
std::vector<std::string> unknownPhones(const std::vector<std::string>& phones,
                                       const VisemeTable& table);

}  // namespace phonoscope::speechmap
