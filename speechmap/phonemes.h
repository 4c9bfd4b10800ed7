// Phoneme timings (SPEC 6, 9): the phones of the dialogue with their times in seconds, read
// from the files users hand over (TSV, Praat TextGrid, Rhubarb Lip Sync JSON) or made by
// the aligner. Silences are not listed: a gap between phones is the mouth at rest.
#pragma once

#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct PhoneInterval {
  double start_s = 0.0;
  double end_s = 0.0;
  std::string phone;  // ARPAbet as in cmudict (stress digits allowed), a viseme class name,
                      // or "rhubarb:A".."rhubarb:H" for Rhubarb mouth shapes
  std::string word;   // the word it belongs to, when known
};

// True for the labels aligners use for silence and noise: "", sil, sp, spn, pau, <sil>, ...
bool isSilenceLabel(const std::string& label);

// TSV (or any blank-separated columns): START_S END_S PHONE [WORD] per line; '#' comments,
// blank lines and one leading header line are ignored.
std::vector<PhoneInterval> parsePhoneTsv(const std::string& text, const std::string& name);

// Praat TextGrid, long or short text format (UTF-8 or UTF-16). `tier` names the interval
// tier holding the phones; empty picks one named phones/phone/phonemes/segments, else the
// first interval tier not named words. Words come from a tier named words, when present.
std::vector<PhoneInterval> parseTextGrid(const std::string& text, const std::string& name,
                                         const std::string& tier = "");

// Rhubarb Lip Sync JSON: {"mouthCues":[{"start":S,"end":E,"value":"A".."H"|"X"}...]}.
// Shapes become phones "rhubarb:A".."rhubarb:H"; X (idle) is rest and is left out.
std::vector<PhoneInterval> parseRhubarbJson(const std::string& text, const std::string& name);

// Reads a file of any of the three kinds, told apart by content. Every reader rejects
// negative times, an end before its start and phones that overlap the one before,
// throwing std::runtime_error "path:line: problem" (JSON: "path: mouthCues[i]: problem").
std::vector<PhoneInterval> readPhoneFile(const std::string& path, const std::string& tier = "");

}  // namespace phonoscope::speechmap
