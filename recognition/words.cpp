// The words of a transcript as the dictionary spells them, and guessed pronunciations
// for words it lacks (recognition/align.h).
#include "recognition/align.h"

#include "common/text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace phonoscope::recognition {

namespace {

// ---- transcript words ----

const char* const kOnes[] = {"zero", "one", "two", "three", "four", "five", "six", "seven",
                             "eight", "nine", "ten", "eleven", "twelve", "thirteen", "fourteen",
                             "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"};
const char* const kTens[] = {"", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy",
                             "eighty", "ninety"};

std::string tooLong(const std::string& token, const std::string& name) {
  std::size_t cut = 20;  // on a character boundary
  while (cut < token.size() && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;
  return name + ": word '" + token.substr(0, cut) + "...' has more than " + std::to_string(kMaxWordLetters) +
         " letters, the limit of a word";
}

void spellNumber(long n, std::vector<std::string>& out) {
  if (n < 20) {
    out.push_back(kOnes[n]);
    return;
  }
  if (n < 100) {
    out.push_back(kTens[n / 10]);
    if (n % 10) out.push_back(kOnes[n % 10]);
    return;
  }
  const std::pair<long, const char*> scales[] = {
      {1000000000L, "billion"}, {1000000L, "million"}, {1000L, "thousand"}, {100L, "hundred"}};
  for (const auto& [scale, name] : scales) {
    if (n < scale) continue;
    spellNumber(n / scale, out);
    out.push_back(name);
    if (n % scale) spellNumber(n % scale, out);
    return;
  }
}

void addToken(const std::string& token, const std::string& name, std::vector<std::string>& out) {
  std::string word;
  for (std::size_t i = 0; i < token.size(); ++i) {
    const unsigned char c = token[i];
    const bool innerApostrophe = c == '\'' && !word.empty() && i + 1 < token.size() &&
                                 std::isalpha(static_cast<unsigned char>(token[i + 1]));
    if (std::isalnum(c) || innerApostrophe) word += char(std::tolower(c));
  }
  if (word.empty()) return;
  if (word.size() > kMaxWordLetters) throw std::runtime_error(tooLong(token, name));
  const bool number = std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isdigit(c); });
  if (number && word.size() <= 12) spellNumber(std::stol(word), out);
  else if (number) for (char d : word) out.push_back(kOnes[d - '0']);
  else out.push_back(word);
}

// ---- letter-to-sound rules for words the dictionary lacks ----

bool isVowelLetter(char c) { return std::string("aeiouy").find(c) != std::string::npos; }

struct Rule {
  const char* letters;
  const char* phones;
};

// Longest spellings first; c and g soften before e, i, y; a final e is silent.
const Rule kRules[] = {
    {"tion", "SH AH N"}, {"sion", "ZH AH N"}, {"ough", "AO"}, {"eigh", "EY"}, {"tch", "CH"},
    {"igh", "AY"}, {"sch", "S K"}, {"dge", "JH"}, {"ph", "F"}, {"sh", "SH"}, {"ch", "CH"},
    {"th", "TH"}, {"wh", "W"}, {"ck", "K"}, {"ng", "NG"}, {"qu", "K W"}, {"kn", "N"},
    {"wr", "R"}, {"gh", ""}, {"ee", "IY"}, {"ea", "IY"}, {"oo", "UW"}, {"ou", "AW"},
    {"ow", "OW"}, {"oi", "OY"}, {"oy", "OY"}, {"ai", "EY"}, {"ay", "EY"}, {"au", "AO"},
    {"aw", "AO"}, {"ie", "IY"}, {"ei", "EY"}, {"ey", "IY"}, {"er", "ER"}, {"ir", "ER"},
    {"ur", "ER"}, {"ar", "AA R"}, {"or", "AO R"}, {"a", "AE"}, {"b", "B"}, {"d", "D"},
    {"e", "EH"}, {"f", "F"}, {"h", "HH"}, {"i", "IH"}, {"j", "JH"}, {"k", "K"}, {"l", "L"},
    {"m", "M"}, {"n", "N"}, {"o", "AA"}, {"p", "P"}, {"q", "K"}, {"r", "R"}, {"s", "S"},
    {"t", "T"}, {"u", "AH"}, {"v", "V"}, {"w", "W"}, {"x", "K S"}, {"z", "Z"},
};

std::string letterPhones(const std::string& w, std::size_t& i) {
  const char c = w[i];
  const char next = i + 1 < w.size() ? w[i + 1] : '\0';
  const bool soft = next == 'e' || next == 'i' || next == 'y';
  if (c == 'c') return ++i, soft ? "S" : "K";
  if (c == 'g') return ++i, soft ? "JH" : "G";
  if (c == 'y') {
    ++i;
    return i == 1 ? "Y" : (i == w.size() ? "IY" : "IH");
  }
  if (c == 'e' && i + 1 == w.size() && w.size() > 2) return ++i, "";
  if (i + 1 < w.size() && c == next && !isVowelLetter(c)) ++i;  // doubled consonant
  for (const Rule& r : kRules) {
    const std::size_t n = std::char_traits<char>::length(r.letters);
    if (w.compare(i, n, r.letters) == 0) {
      i += n;
      return r.phones;
    }
  }
  ++i;  // a letter without a sound (an apostrophe, a digit)
  return "";
}

}  // namespace

std::vector<std::string> transcriptWords(const std::string& transcript, const std::string& name) {
  common::requireUtf8(transcript, name);
  std::vector<std::string> words;
  std::string token;
  for (char c : transcript + " ") {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '-') {
      addToken(token, name, words);
      token.clear();
      if (words.size() > kMaxTranscriptWords)
        throw std::runtime_error(name + ": more than " + std::to_string(kMaxTranscriptWords) +
                                 " words, the limit of a transcript");
    } else {
      token += c;
    }
  }
  return words;
}

std::string guessPronunciation(const std::string& word) {
  std::string letters;
  for (char c : word)
    if (std::isalpha(static_cast<unsigned char>(c)))
      letters += char(std::tolower(static_cast<unsigned char>(c)));
  std::string phones;
  for (std::size_t i = 0; i < letters.size();) {
    const std::string p = letterPhones(letters, i);
    if (!p.empty()) phones += (phones.empty() ? "" : " ") + p;
  }
  return phones.empty() ? "AH" : phones;
}

}  // namespace phonoscope::recognition
