// Phoneme timings (SPEC 6, 9): the phones of the dialogue with their times in seconds, read
// from the files users hand over (TSV, Praat TextGrid) or made by the aligner, and the
// mouth cues other lip-sync tools write (Rhubarb Lip Sync TSV, JSON and XML, Moho switch
// data, Papagayo projects), whose shapes become phones "rhubarb:A".."rhubarb:H". Silences
// are not listed: a gap between phones is the mouth at rest.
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

// Rhubarb Lip Sync TSV: `START<TAB>SHAPE` per cue, shapes A-H or X; each cue lasts to the
// next line's start, and the last line (Rhubarb's closing X) marks the end.
std::vector<PhoneInterval> parseRhubarbTsv(const std::string& text, const std::string& name);

// Rhubarb Lip Sync XML: <rhubarbResult> ... <mouthCues><mouthCue start="S" end="E">A</mouthCue>
// ... </mouthCues></rhubarbResult>.
std::vector<PhoneInterval> parseRhubarbXml(const std::string& text, const std::string& name);

// Mouth shapes are named by Rhubarb's letters (A-H, X) or by Preston Blair's names, as
// Rhubarb's --datUsePrestonBlair writes them (MBP A, etc B, E C, AI D, O E, U F, FV G, L H,
// rest X) and Papagayo's sets have them (WQ: F, puckered). A file uses one naming or the
// other: Preston Blair's when every name in it is one of his ("E" is his, C), else letters.

// Moho switch data: `MohoSwitch1`, then `FRAME SHAPE` per switch, frames from 1 at `fps`
// (the file does not say its rate); each switch holds to the next, the last for one frame.
std::vector<PhoneInterval> parseMohoSwitch(const std::string& text, const std::string& name, double fps);

// Papagayo (.pgo, "lipsync version 1"): the sound, the frame rate, then per voice its
// phrases, words (`WORD START END COUNT`) and phonemes (`FRAME LABEL`), frames from 0. A
// phoneme holds to the next one of its word, the last to the end of the word's end frame.
// `voice` names the voice to read (empty: the first). Labels are shapes when every label of
// the file is one (by either naming); otherwise they are phones as they stand (Papagayo-NG's
// CMU set is ARPAbet); "rest" is silence.
std::vector<PhoneInterval> parsePapagayo(const std::string& text, const std::string& name,
                                         const std::string& voice = "");

// Reads a file of any of these kinds, told apart by content: Rhubarb JSON ('{'), TextGrid
// ("ooTextFile"), Moho ("MohoSwitch1", read at `switch_fps`), Papagayo ("lipsync version
// 1"; `tier` names the voice), Rhubarb XML ('<'), Rhubarb TSV (two columns, a shape
// second), else phone TSV. Every reader rejects negative times, an end before its start
// and phones that overlap the one before, throwing std::runtime_error "path:line: problem"
// (JSON: "path: mouthCues[i]: problem").
std::vector<PhoneInterval> readPhoneFile(const std::string& path, const std::string& tier = "",
                                         double switch_fps = 25);

}  // namespace phonoscope::speechmap
