#include "speechmap/phonemes.h"

#include "common/text.h"
#include "speechmap/detail/phone_readers.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace phonoscope::speechmap {

namespace {

using detail::IntervalChecker;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", s);
  return text;
}

bool isNumber(const std::string& token) {
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size();
}

// ---- TextGrid ----

struct Token {
  std::string text;
  bool quoted = false;
  int line = 0;
};

void appendUtf8(std::string& out, unsigned code) {
  if (code < 0x80) {
    out += char(code);
  } else if (code < 0x800) {
    out += char(0xC0 | (code >> 6));
    out += char(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += char(0xE0 | (code >> 12));
    out += char(0x80 | ((code >> 6) & 0x3F));
    out += char(0x80 | (code & 0x3F));
  } else {
    out += char(0xF0 | (code >> 18));
    out += char(0x80 | ((code >> 12) & 0x3F));
    out += char(0x80 | ((code >> 6) & 0x3F));
    out += char(0x80 | (code & 0x3F));
  }
}

// Praat writes UTF-16 (with a byte order mark) when a label needs it; everything else is UTF-8.
std::string toUtf8(const std::string& raw) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(raw[i]); };
  if (raw.size() >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF)
    return raw.substr(3);
  if (raw.size() < 2 || !((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) == 0xFE && byte(1) == 0xFF)))
    return raw;
  const bool little = byte(0) == 0xFF;
  std::string out;
  for (std::size_t i = 2; i + 1 < raw.size(); i += 2) {
    unsigned unit = little ? byte(i) | (byte(i + 1) << 8) : (byte(i) << 8) | byte(i + 1);
    if (unit >= 0xD800 && unit < 0xDC00 && i + 3 < raw.size()) {
      unsigned low = little ? byte(i + 2) | (byte(i + 3) << 8) : (byte(i + 2) << 8) | byte(i + 3);
      unit = 0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00);
      i += 2;
    }
    appendUtf8(out, unit);
  }
  return out;
}

// The values of a TextGrid in order, both formats: quoted texts and numbers. Everything
// else is layout: long-format keys ("xmin ="), headers ("item [1]:"), flags ("<exists>").
std::vector<Token> textGridTokens(const std::string& text) {
  std::vector<Token> tokens;
  std::istringstream in(text);
  int number = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++number;
    std::size_t i = 0;
    while (i < line.size()) {
      if (line[i] != '"') {
        std::size_t end = i;
        while (end < line.size() && line[end] != '"' &&
               !std::isspace(static_cast<unsigned char>(line[end])))
          ++end;
        std::string word = line.substr(i, end - i);
        if (isNumber(word)) tokens.push_back({word, false, number});
        i = end == i ? i + 1 : end;
        continue;
      }
      Token t{"", true, number};
      for (++i;; ++i) {
        if (i >= line.size()) {  // a label running over lines
          if (!std::getline(in, line))
            throw std::runtime_error(std::to_string(t.line) + ": unterminated text");
          ++number;
          t.text += '\n';
          i = std::size_t(-1);
          continue;
        }
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          t.text += '"';  // "" is a quote inside a text
          ++i;
        } else if (line[i] == '"') {
          ++i;
          break;
        } else {
          t.text += line[i];
        }
      }
      tokens.push_back(std::move(t));
    }
  }
  return tokens;
}

struct Tier {
  std::string kind, name;
  std::vector<PhoneInterval> intervals;  // text in .phone, silences kept here
  std::vector<int> lines;
};

class TokenReader {
 public:
  TokenReader(std::vector<Token> tokens, std::string name)
      : tokens_(std::move(tokens)), name_(std::move(name)) {}
  bool done() const { return next_ >= tokens_.size(); }
  const Token& take(const char* what) {
    if (done()) throw std::runtime_error(name_ + ": file ends early (expected " + what + ")");
    return tokens_[next_++];
  }
  std::string text(const char* what) {
    const Token& t = take(what);
    if (!t.quoted) fail(t, std::string("expected ") + what + " (a quoted text)");
    return t.text;
  }
  double number(const char* what) {
    const Token& t = take(what);
    if (t.quoted || !isNumber(t.text)) fail(t, std::string("expected ") + what + " (a number)");
    return std::strtod(t.text.c_str(), nullptr);
  }
  // A count of items that follow, each at least one token: a whole number no larger than
  // the tokens left.
  int count(const char* what) {
    const Token& t = take(what);
    const double n = isNumber(t.text) && !t.quoted ? std::strtod(t.text.c_str(), nullptr) : -1;
    if (!(n >= 0 && n <= double(tokens_.size() - next_)) || n != std::floor(n))
      fail(t, std::string("expected ") + what + " (a whole number of at most " + std::to_string(tokens_.size() - next_) +
                  ", the items that follow)");
    return int(n);
  }
  int lastLine() const { return next_ ? tokens_[next_ - 1].line : 0; }
  [[noreturn]] void fail(const Token& t, const std::string& problem) const {
    throw std::runtime_error(name_ + ":" + std::to_string(t.line) + ": " + problem);
  }

 private:
  std::vector<Token> tokens_;
  std::string name_;
  std::size_t next_ = 0;
};

Tier readTier(TokenReader& in) {
  Tier tier;
  tier.kind = in.text("tier class");
  tier.name = in.text("tier name");
  in.number("tier xmin");
  in.number("tier xmax");
  const int count = in.count("interval count");
  for (int i = 0; i < count; ++i) {
    PhoneInterval p;
    p.start_s = in.number("time");
    tier.lines.push_back(in.lastLine());
    if (tier.kind == "IntervalTier") p.end_s = in.number("interval end");
    else p.end_s = p.start_s;
    p.phone = in.text("label");
    tier.intervals.push_back(std::move(p));
  }
  return tier;
}

const Tier* pickPhoneTier(const std::vector<Tier>& tiers, const std::string& wanted,
                          const std::string& name) {
  const auto intervalTier = [](const Tier& t) { return t.kind == "IntervalTier"; };
  if (!wanted.empty()) {
    for (const Tier& t : tiers)
      if (t.name == wanted && intervalTier(t)) return &t;
    throw std::runtime_error(name + ": no interval tier named '" + wanted + "'");
  }
  for (const char* preferred : {"phones", "phone", "phonemes", "phoneme", "segments", "segment"})
    for (const Tier& t : tiers)
      if (intervalTier(t) && lower(t.name) == preferred) return &t;
  for (const Tier& t : tiers)
    if (intervalTier(t) && lower(t.name) != "words" && lower(t.name) != "word") return &t;
  throw std::runtime_error(name + ": no interval tier of phones");
}

std::string wordAt(const std::vector<Tier>& tiers, double time_s) {
  for (const Tier& t : tiers) {
    if (t.kind != "IntervalTier" || (lower(t.name) != "words" && lower(t.name) != "word")) continue;
    for (const PhoneInterval& w : t.intervals)
      if (w.start_s <= time_s && time_s < w.end_s && !isSilenceLabel(w.phone)) return w.phone;
  }
  return "";
}

}  // namespace

void detail::IntervalChecker::check(const PhoneInterval& phone, const std::string& where) {
  if (!std::isfinite(phone.start_s) || !std::isfinite(phone.end_s))
    throw std::runtime_error(where + ": time is not a finite number");
  if (phone.start_s < 0 || phone.end_s < 0) throw std::runtime_error(where + ": negative time");
  if (phone.end_s < phone.start_s)
    throw std::runtime_error(where + ": ends (" + seconds(phone.end_s) + ") before it starts (" +
                             seconds(phone.start_s) + ")");
  if (phone.start_s < previous_end_s_ - 1e-6)
    throw std::runtime_error(where + ": starts at " + seconds(phone.start_s) + ", before the previous interval ends (" +
                             seconds(previous_end_s_) + ")");
  previous_end_s_ = phone.end_s;
}

bool isSilenceLabel(const std::string& label) {
  std::string l = lower(label);
  l.erase(std::remove_if(l.begin(), l.end(), [](unsigned char c) { return std::isspace(c); }),
          l.end());
  return l.empty() || l == "sil" || l == "sp" || l == "spn" || l == "pau" || l == "<sil>" ||
         l == "<s>" || l == "</s>" || l == "h#" || l == "silence" || l == "noise" ||
         (l.front() == '[' && l.back() == ']') || (l.front() == '+' && l.back() == '+');
}

std::vector<PhoneInterval> parsePhoneTsv(const std::string& text, const std::string& name) {
  common::requireUtf8(text, name);
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  std::istringstream in(text);
  int number = 0;
  bool seenData = false;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string where = name + ":" + std::to_string(number);
    std::istringstream fields(line.substr(0, line.find('#')));
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    if (!seenData && !isNumber(f[0])) {  // a header line
      seenData = true;
      continue;
    }
    seenData = true;
    if (f.size() < 3 || f.size() > 4)
      throw std::runtime_error(where + ": expected START_S END_S PHONE [WORD]");
    PhoneInterval p{common::parseNumber(f[0], where), common::parseNumber(f[1], where), f[2],
                    f.size() == 4 ? f[3] : ""};
    checker.check(p, where);
    if (!isSilenceLabel(p.phone)) phones.push_back(std::move(p));
  }
  return phones;
}

std::vector<PhoneInterval> parseTextGrid(const std::string& text, const std::string& name,
                                         const std::string& tier) {
  const std::string utf8 = toUtf8(text);
  common::requireUtf8(utf8, name);
  std::vector<Token> tokens;
  try {
    tokens = textGridTokens(utf8);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(name + ":" + e.what());
  }
  TokenReader in(std::move(tokens), name);
  if (in.text("file type") != "ooTextFile")
    throw std::runtime_error(name + ": not a Praat text file (no 'ooTextFile' header)");
  if (in.text("object class") != "TextGrid")
    throw std::runtime_error(name + ": not a TextGrid");
  in.number("xmin");
  in.number("xmax");
  const int tierCount = in.count("tier count");
  std::vector<Tier> tiers;
  for (int i = 0; i < tierCount; ++i) tiers.push_back(readTier(in));

  const Tier* phoneTier = pickPhoneTier(tiers, tier, name);
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  for (std::size_t i = 0; i < phoneTier->intervals.size(); ++i) {
    PhoneInterval p = phoneTier->intervals[i];
    checker.check(p, name + ":" + std::to_string(phoneTier->lines[i]));
    if (isSilenceLabel(p.phone)) continue;
    p.word = wordAt(tiers, (p.start_s + p.end_s) / 2);
    phones.push_back(std::move(p));
  }
  return phones;
}

std::vector<PhoneInterval> parseRhubarbJson(const std::string& text, const std::string& name) {
  using nlohmann::json;
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw std::runtime_error(name + ": not a JSON file");
  if (!doc.contains("mouthCues") || !doc["mouthCues"].is_array())
    throw std::runtime_error(name + ": no 'mouthCues' list (not Rhubarb JSON)");
  std::vector<PhoneInterval> phones;
  IntervalChecker checker;
  const json& cues = doc["mouthCues"];
  for (std::size_t i = 0; i < cues.size(); ++i) {
    const std::string where = name + ": mouthCues[" + std::to_string(i) + "]";
    const json& cue = cues[i];
    if (!cue.is_object() || !cue.contains("start") || !cue["start"].is_number() ||
        !cue.contains("end") || !cue["end"].is_number() || !cue.contains("value") ||
        !cue["value"].is_string())
      throw std::runtime_error(where + ": expected {\"start\":S,\"end\":E,\"value\":\"A\"}");
    const std::string shape = cue["value"].get<std::string>();
    if (shape.size() != 1 || std::string("ABCDEFGHX").find(shape) == std::string::npos)
      throw std::runtime_error(where + ": unknown mouth shape '" + shape + "' (A-H or X)");
    PhoneInterval p{cue["start"].get<double>(), cue["end"].get<double>(), "rhubarb:" + shape, ""};
    checker.check(p, where);
    if (shape != "X") phones.push_back(std::move(p));
  }
  return phones;
}

std::vector<PhoneInterval> readPhoneFile(const std::string& path, const std::string& tier, double switch_fps) {
  const std::string text = common::readTextFile(path);
  const std::string utf8 = toUtf8(text);
  const std::size_t first = utf8.find_first_not_of(" \t\r\n");
  const std::string start = first == std::string::npos ? "" : utf8.substr(first, 32);
  if (start.rfind('{', 0) == 0) return parseRhubarbJson(utf8, path);
  if (utf8.find("ooTextFile") != std::string::npos) return parseTextGrid(text, path, tier);
  if (start.rfind("MohoSwitch1", 0) == 0) return parseMohoSwitch(utf8, path, switch_fps);
  if (start.rfind("lipsync version 1", 0) == 0) return parsePapagayo(utf8, path, tier);
  if (start.rfind('<', 0) == 0) return parseRhubarbXml(utf8, path);
  if (detail::isRhubarbTsv(utf8)) return parseRhubarbTsv(utf8, path);
  return parsePhoneTsv(utf8, path);
}

}  // namespace phonoscope::speechmap
