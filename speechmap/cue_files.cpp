// The mouth cues other lip-sync tools write, read as phones (speechmap/phonemes.h):
// Rhubarb Lip Sync's TSV and XML (its JSON is read in phonemes.cpp), Moho switch data and
// Papagayo projects. Shapes become "rhubarb:A".."rhubarb:H"; X and rest are silence.
#include "speechmap/detail/phone_readers.h"

#include "common/text.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace phonoscope::speechmap {
namespace {

using detail::IntervalChecker;

const std::map<std::string, char> kPrestonBlair = {{"MBP", 'A'}, {"etc", 'B'}, {"E", 'C'}, {"AI", 'D'},
                                                  {"O", 'E'},   {"U", 'F'},   {"WQ", 'F'}, {"FV", 'G'},
                                                  {"L", 'H'},   {"rest", 'X'}};

bool isShapeLetter(const std::string& s) { return s.size() == 1 && std::string("ABCDEFGHX").find(s[0]) != std::string::npos; }

// The lines of `text`, without carriage returns.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> lineFields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

// A cue of `shape` from start to end, checked, kept unless it is rest.
void addCue(std::vector<PhoneInterval>& phones, IntervalChecker& checker, double start_s, double end_s, char shape,
            const std::string& where, const std::string& word = "") {
  PhoneInterval p{start_s, end_s, std::string("rhubarb:") + shape, word};
  checker.check(p, where);
  if (shape != 'X') phones.push_back(std::move(p));
}

// The labels a file uses as shapes, when all of them are Preston Blair's or all Rhubarb's
// letters ("rest" is both); otherwise empty: the labels are phones.
std::map<std::string, char> shapeNaming(const std::set<std::string>& labels) {
  bool blair = true, letters = true;
  for (const std::string& l : labels) {
    blair = blair && kPrestonBlair.count(l);
    letters = letters && (isShapeLetter(l) || l == "rest");
  }
  std::map<std::string, char> naming;
  for (const std::string& l : labels)
    if (blair || letters) naming[l] = blair ? kPrestonBlair.at(l) : (l == "rest" ? 'X' : l[0]);
  return naming;
}

double xmlAttribute(const std::string& element, const std::string& name, const std::string& where) {
  for (const char quote : {'"', '\''}) {
    const std::size_t at = element.find(" " + name + "=" + quote);
    if (at == std::string::npos) continue;
    const std::size_t from = at + name.size() + 3, to = element.find(quote, from);
    return common::parseNumber(element.substr(from, to - from), where);
  }
  throw std::runtime_error(where + ": mouthCue without the " + name + " attribute");
}

// A Papagayo project read line by line, each line's position known for messages.
class PgoReader {
 public:
  PgoReader(const std::string& text, const std::string& name) : lines_(lines(text)), name_(name) {}
  std::string where() const { return name_ + ":" + std::to_string(next_); }  // the line last read
  std::string text(const char* what) {
    if (next_ >= lines_.size()) throw std::runtime_error(name_ + ": file ends early (expected " + what + ")");
    return common::trimmed(lines_[next_++]);
  }
  std::vector<std::string> fields(const char* what, std::size_t at_least) {
    std::vector<std::string> f = lineFields(text(what));
    if (f.size() < at_least) throw std::runtime_error(where() + ": expected " + what);
    return f;
  }
  int frame(const std::string& token) {
    const int value = common::parseFrame(token, where());
    if (value < 0) throw std::runtime_error(where() + ": negative frame " + token);
    return value;
  }
  int count(const char* what) {
    const std::vector<std::string> f = fields(what, 1);
    if (f.size() != 1) throw std::runtime_error(where() + ": expected " + what);
    return frame(f[0]);
  }

 private:
  std::vector<std::string> lines_;
  std::string name_;
  std::size_t next_ = 0;
};

struct PgoPhoneme {
  int frame = 0, end = 0;  // frames from 0, end exclusive
  std::string label, word, where;
};

std::string joined(const std::vector<std::string>& f, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t k = from; k < to; ++k) out += (out.empty() ? "" : " ") + f[k];
  return out;
}

// The phonemes of one voice (after its name), in order: each to the next of its word, the
// last to the end of the word's end frame.
std::vector<PgoPhoneme> readVoice(PgoReader& in) {
  std::vector<PgoPhoneme> out;
  in.text("the voice's text");
  const int phrases = in.count("the phrase count");
  for (int p = 0; p < phrases; ++p) {
    in.text("a phrase's text");
    in.count("the phrase's start frame");
    in.count("the phrase's end frame");
    const int words = in.count("the word count");
    for (int w = 0; w < words; ++w) {
      const std::vector<std::string> f = in.fields("WORD START END PHONEMES", 4);
      const std::string word = joined(f, 0, f.size() - 3);
      const int end = in.frame(f[f.size() - 2]), phonemes = in.frame(f.back());
      const std::size_t first = out.size();
      for (int k = 0; k < phonemes; ++k) {
        const std::vector<std::string> g = in.fields("FRAME PHONEME", 2);
        out.push_back({in.frame(g[0]), 0, joined(g, 1, g.size()), word, in.where()});
      }
      for (std::size_t i = first; i < out.size(); ++i) out[i].end = i + 1 < out.size() ? out[i + 1].frame : end + 1;
    }
  }
  return out;
}

int lineAt(const std::string& text, std::size_t offset) {
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n'));
}

}  // namespace

bool detail::isRhubarbTsv(const std::string& text) {
  int cues = 0;
  for (const std::string& line : lines(text)) {
    const std::vector<std::string> f = lineFields(line);
    if (f.empty()) continue;
    char* end = nullptr;
    std::strtod(f[0].c_str(), &end);
    if (f.size() != 2 || *end != '\0' || !isShapeLetter(f[1])) return false;
    ++cues;
  }
  return cues > 0;
}

std::vector<PhoneInterval> parseRhubarbTsv(const std::string& text, const std::string& name) {
  std::vector<std::pair<double, char>> cues;
  std::vector<int> numbers;
  const std::vector<std::string> all = lines(text);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::vector<std::string> f = lineFields(all[i]);
    if (f.empty()) continue;
    const std::string where = name + ":" + std::to_string(i + 1);
    if (f.size() != 2 || !isShapeLetter(f[1])) throw std::runtime_error(where + ": expected START<TAB>SHAPE (A-H or X)");
    cues.emplace_back(common::parseNumber(f[0], where), f[1][0]);
    numbers.push_back(int(i) + 1);
  }
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  for (std::size_t k = 0; k + 1 < cues.size(); ++k)
    addCue(phones, checker, cues[k].first, cues[k + 1].first, cues[k].second, name + ":" + std::to_string(numbers[k + 1]));
  return phones;
}

std::vector<PhoneInterval> parseRhubarbXml(const std::string& text, const std::string& name) {
  if (text.find("<rhubarbResult") == std::string::npos)
    throw std::runtime_error(name + ": no <rhubarbResult> element (not Rhubarb XML)");
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  for (std::size_t at = text.find("<mouthCue "); at != std::string::npos; at = text.find("<mouthCue ", at + 1)) {
    const std::string where = name + ":" + std::to_string(lineAt(text, at));
    const std::size_t open = text.find('>', at), close = text.find("</mouthCue>", at);
    if (open == std::string::npos || close == std::string::npos || close < open)
      throw std::runtime_error(where + ": expected <mouthCue start=\"S\" end=\"E\">SHAPE</mouthCue>");
    const std::string element = text.substr(at, open - at);
    const std::string shape = common::trimmed(text.substr(open + 1, close - open - 1));
    if (!isShapeLetter(shape)) throw std::runtime_error(where + ": unknown mouth shape '" + shape + "' (A-H or X)");
    addCue(phones, checker, xmlAttribute(element, "start", where), xmlAttribute(element, "end", where), shape[0], where);
  }
  return phones;
}

std::vector<PhoneInterval> parseMohoSwitch(const std::string& text, const std::string& name, double fps) {
  const std::vector<std::string> all = lines(text);
  if (all.empty() || common::trimmed(all[0]) != "MohoSwitch1")
    throw std::runtime_error(name + ":1: expected MohoSwitch1 (not Moho switch data)");
  std::vector<std::pair<int, std::string>> switches;
  std::vector<int> numbers;
  std::set<std::string> labels;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const std::vector<std::string> f = lineFields(all[i]);
    if (f.empty()) continue;
    const std::string where = name + ":" + std::to_string(i + 1);
    if (f.size() != 2) throw std::runtime_error(where + ": expected FRAME SHAPE");
    const int frame = common::parseFrame(f[0], where);
    if (frame < 1) throw std::runtime_error(where + ": frame " + f[0] + " (frames count from 1)");
    if (!isShapeLetter(f[1]) && !kPrestonBlair.count(f[1]))
      throw std::runtime_error(where + ": unknown mouth shape '" + f[1] +
                               "' (A-H, X or Preston Blair's AI E O U etc L WQ MBP FV rest)");
    switches.emplace_back(frame, f[1]);
    numbers.push_back(int(i) + 1);
    labels.insert(f[1]);
  }
  const std::map<std::string, char> shapes = shapeNaming(labels);
  if (shapes.empty()) throw std::runtime_error(name + ": mixes Rhubarb's letters and Preston Blair's names");
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  for (std::size_t k = 0; k < switches.size(); ++k) {
    const int end = k + 1 < switches.size() ? switches[k + 1].first : switches[k].first + 1;
    addCue(phones, checker, (switches[k].first - 1) / fps, (end - 1) / fps, shapes.at(switches[k].second),
           name + ":" + std::to_string(numbers[std::min(k + 1, numbers.size() - 1)]));
  }
  return phones;
}

std::vector<PhoneInterval> parsePapagayo(const std::string& text, const std::string& name, const std::string& voice) {
  PgoReader in(text, name);
  if (in.text("the header") != "lipsync version 1")
    throw std::runtime_error(name + ":1: expected 'lipsync version 1' (not a Papagayo project)");
  in.text("the sound file");
  const int fps = in.count("the frame rate");
  if (fps < 1) throw std::runtime_error(in.where() + ": frame rate " + std::to_string(fps));
  in.count("the duration in frames");
  const int voices = in.count("the voice count");
  std::vector<PgoPhoneme> chosen;
  std::string names;
  std::set<std::string> labels;  // the whole file's: the phoneme set is the document's
  bool found = false;
  for (int v = 0; v < voices; ++v) {
    const std::string voiceName = in.text("a voice's name");
    std::vector<PgoPhoneme> phonemes = readVoice(in);
    for (const PgoPhoneme& p : phonemes) labels.insert(p.label);
    names += (names.empty() ? "" : ", ") + voiceName;
    if (!found && (voice.empty() || voiceName == voice)) chosen = std::move(phonemes), found = true;
  }
  if (!found) throw std::runtime_error(name + ": no voice named '" + voice + "' (voices: " + names + ")");
  const std::map<std::string, char> shapes = shapeNaming(labels);
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  for (const PgoPhoneme& p : chosen) {
    const double start_s = double(p.frame) / fps, end_s = double(p.end) / fps;
    if (!shapes.empty()) {
      addCue(phones, checker, start_s, end_s, shapes.at(p.label), p.where, p.word);
      continue;
    }
    PhoneInterval phone{start_s, end_s, p.label, p.word};
    checker.check(phone, p.where);
    if (p.label != "rest" && !isSilenceLabel(p.label)) phones.push_back(std::move(phone));
  }
  return phones;
}

}  // namespace phonoscope::speechmap
