#include "recognition/align.h"

#include <pocketsphinx.h>
#include <sphinxbase/err.h>
#include <sphinxbase/fsg_model.h>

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

void addToken(const std::string& token, std::vector<std::string>& out) {
  std::string word;
  for (std::size_t i = 0; i < token.size(); ++i) {
    const unsigned char c = token[i];
    const bool innerApostrophe = c == '\'' && !word.empty() && i + 1 < token.size() &&
                                 std::isalpha(static_cast<unsigned char>(token[i + 1]));
    if (std::isalnum(c) || innerApostrophe) word += char(std::tolower(c));
  }
  if (word.empty()) return;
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

// ---- PocketSphinx ----

// The phone words: each ARPAbet phone is also a dictionary word "ph_<phone>".
std::string phoneWord(const std::string& phone) {
  std::string w = "ph_";
  for (char c : phone) w += char(std::tolower(static_cast<unsigned char>(c)));
  return w;
}

std::vector<std::string> splitPhones(const std::string& pronunciation) {
  std::istringstream in(pronunciation);
  std::vector<std::string> phones;
  for (std::string p; in >> p;) phones.push_back(p);
  return phones;
}

struct Token {
  std::string phone;
  double start_s, end_s;
};

}  // namespace

std::vector<std::string> transcriptWords(const std::string& transcript) {
  std::vector<std::string> words;
  std::string token;
  for (char c : transcript + " ") {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '-') {
      addToken(token, words);
      token.clear();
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

struct Aligner::Decoder {
  cmd_ln_t* config = nullptr;
  ps_decoder_t* ps = nullptr;
  std::vector<std::string> phoneSet;
  double frame_rate = 100.0;
  double frame_shift_s = 0;  // from a frame's first sample to the boundary between frames

  ~Decoder() {
    if (ps) ps_free(ps);
    if (config) cmd_ln_free_r(config);
  }

  // Every pronunciation the dictionary holds for `word` ("word", "word(2)", ...).
  std::vector<std::vector<std::string>> pronunciations(const std::string& word) {
    std::vector<std::vector<std::string>> out;
    for (int variant = 1;; ++variant) {
      std::string key = variant == 1 ? word : word + "(" + std::to_string(variant) + ")";
      char* p = ps_lookup_word(ps, key.c_str());
      if (!p) break;
      out.push_back(splitPhones(p));
      std::free(p);
    }
    return out;
  }

  void addPhoneWord(const std::string& phone) {
    const std::string w = phoneWord(phone);
    char* known = ps_lookup_word(ps, w.c_str());
    if (known) {
      std::free(known);
      return;
    }
    if (ps_add_word(ps, w.c_str(), phone.c_str(), 0) < 0)
      throw std::runtime_error("pocketsphinx: phone '" + phone + "' is not in the acoustic model");
  }
};

Aligner::Aligner(const AlignOptions& options) : decoder_(std::make_unique<Decoder>()) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(options.model_dir))
    throw std::runtime_error(options.model_dir +
                             ": PocketSphinx acoustic model not found (install pocketsphinx-en-us)");
  if (!fs::is_regular_file(options.dictionary))
    throw std::runtime_error(options.dictionary +
                             ": pronunciation dictionary not found (install pocketsphinx-en-us)");
  err_set_logfp(nullptr);
  // Wide beams: the grammar is one sentence, so the search stays small and always ends.
  // No silence removal: it drops frames, and the phone times would shift.
  decoder_->config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", options.model_dir.c_str(),
                                 "-dict", options.dictionary.c_str(), "-logfn", "/dev/null",
                                 "-remove_silence", "no", "-bestpath", "no", "-beam", "1e-80",
                                 "-pbeam", "1e-80", "-wbeam", "1e-60", nullptr);
  if (decoder_->config) decoder_->ps = ps_init(decoder_->config);
  if (!decoder_->ps) throw std::runtime_error(options.model_dir + ": PocketSphinx cannot load the model");
  decoder_->frame_rate = cmd_ln_int32_r(decoder_->config, "-frate");
  // Frame k analyses the window [k / frate, k / frate + wlen]; the boundary between frames
  // k - 1 and k lies midway between their window centres, wlen / 2 - 1 / (2 frate) after
  // k / frate (7.8 ms for the en-us model), not at k / frate.
  const double window_s = cmd_ln_float32_r(decoder_->config, "-wlen");
  decoder_->frame_shift_s = std::max(0.0, window_s / 2 - 0.5 / decoder_->frame_rate);
}

Aligner::~Aligner() = default;

namespace {

struct WordPlan {
  std::string word;
  bool guessed = false;
  std::vector<std::vector<std::string>> variants;  // pronunciations, each a phone list
};

// The grammar: the words in order, each any of its pronunciations, phone by phone, with
// optional silence or noise between the words.
fsg_model_t* sentenceGrammar(const std::vector<WordPlan>& plan, logmath_t* lmath) {
  int states = 1;
  for (const WordPlan& w : plan) {
    states += 1;
    for (const auto& v : w.variants) states += int(v.size()) - 1;
  }
  fsg_model_t* fsg = fsg_model_init("phonoscope_align", lmath, 1.0, states);
  int wordStart = 0, next = 1;
  std::vector<int> boundaries{0};
  for (const WordPlan& w : plan) {
    const int wordEnd = next++;
    boundaries.push_back(wordEnd);
    for (const auto& v : w.variants) {
      int from = wordStart;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const int to = i + 1 == v.size() ? wordEnd : next++;
        fsg_model_trans_add(fsg, from, to, 0, fsg_model_word_add(fsg, phoneWord(v[i]).c_str()));
        from = to;
      }
    }
    wordStart = wordEnd;
  }
  fsg->start_state = 0;
  fsg->final_state = wordStart;
  // Silence and noise between words only, never inside one.
  for (int state : boundaries)
    for (const char* filler : {"<sil>", "[NOISE]"}) fsg_model_add_silence(fsg, filler, state, 0.1f);
  return fsg;
}

// Which pronunciation each word took, matching the decoded phones in order (dynamic
// programming over word x phone position; pronunciations may be prefixes of each other).
std::vector<int> chosenVariants(const std::vector<WordPlan>& plan, const std::vector<Token>& tokens) {
  const std::size_t W = plan.size(), P = tokens.size();
  std::vector<std::vector<int>> via(W + 1, std::vector<int>(P + 1, -2));  // -2 unreachable
  via[0][0] = -1;
  for (std::size_t w = 0; w < W; ++w)
    for (std::size_t p = 0; p <= P; ++p) {
      if (via[w][p] == -2) continue;
      for (std::size_t v = 0; v < plan[w].variants.size(); ++v) {
        const auto& phones = plan[w].variants[v];
        if (p + phones.size() > P) continue;
        bool same = true;
        for (std::size_t i = 0; i < phones.size() && same; ++i) same = tokens[p + i].phone == phones[i];
        if (same && via[w + 1][p + phones.size()] == -2) via[w + 1][p + phones.size()] = int(v);
      }
    }
  if (via[W][P] == -2) throw std::runtime_error("pocketsphinx: decoded phones do not match the transcript");
  std::vector<int> chosen(W);
  for (std::size_t w = W, p = P; w > 0; --w) {
    chosen[w - 1] = via[w][p];
    p -= plan[w - 1].variants[chosen[w - 1]].size();
  }
  return chosen;
}

}  // namespace

Alignment Aligner::align(const std::vector<float>& samples, double rate_hz,
                         const std::string& transcript) {
  if (std::fabs(rate_hz - 16000.0) > 0.5)
    throw std::invalid_argument("the aligner needs 16 kHz audio (got " +
                                std::to_string(int(rate_hz)) + " Hz): resample first");
  Decoder& d = *decoder_;
  Alignment result;
  std::vector<WordPlan> plan;
  for (const std::string& word : transcriptWords(transcript)) {
    WordPlan w{word, false, d.pronunciations(word)};
    if (w.variants.empty()) {
      w.guessed = true;
      w.variants.push_back(splitPhones(guessPronunciation(word)));
      if (std::find(result.guessed_words.begin(), result.guessed_words.end(), word) ==
          result.guessed_words.end())
        result.guessed_words.push_back(word);
    }
    for (const auto& v : w.variants)
      for (const std::string& phone : v) d.addPhoneWord(phone);
    plan.push_back(std::move(w));
  }
  if (plan.empty()) throw std::invalid_argument("the transcript has no words");

  fsg_model_t* fsg = sentenceGrammar(plan, ps_get_logmath(d.ps));
  const bool set = ps_set_fsg(d.ps, "phonoscope_align", fsg) == 0 &&
                   ps_set_search(d.ps, "phonoscope_align") == 0;
  fsg_model_free(fsg);  // the search holds its own reference
  if (!set) throw std::runtime_error("pocketsphinx: cannot build the alignment grammar");

  std::vector<int16> pcm(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    pcm[i] = int16(std::lround(std::clamp(samples[i], -1.0f, 1.0f) * 32767.0f));
  ps_start_utt(d.ps);
  ps_process_raw(d.ps, pcm.data(), pcm.size(), FALSE, TRUE);
  ps_end_utt(d.ps);
  int32 score = 0;
  if (!ps_get_hyp(d.ps, &score))
    throw std::runtime_error(
        "pocketsphinx: the transcript could not be aligned to the audio (does it match the speech?)");

  std::vector<Token> tokens;
  for (ps_seg_t* seg = ps_seg_iter(d.ps); seg; seg = ps_seg_next(seg)) {
    const std::string w = ps_seg_word(seg);
    if (w.rfind("ph_", 0) != 0) continue;  // silence and fillers
    int sf = 0, ef = 0;
    ps_seg_frames(seg, &sf, &ef);
    std::string phone = w.substr(3);
    for (char& c : phone) c = char(std::toupper(static_cast<unsigned char>(c)));
    tokens.push_back({phone, sf / d.frame_rate + d.frame_shift_s, (ef + 1) / d.frame_rate + d.frame_shift_s});
  }
  const std::vector<int> chosen = chosenVariants(plan, tokens);
  std::size_t t = 0;
  for (std::size_t w = 0; w < plan.size(); ++w) {
    const std::size_t n = plan[w].variants[chosen[w]].size();
    result.words.push_back({tokens[t].start_s, tokens[t + n - 1].end_s, plan[w].word, plan[w].guessed});
    for (std::size_t i = 0; i < n; ++i, ++t)
      result.phones.push_back({tokens[t].start_s, tokens[t].end_s, tokens[t].phone, plan[w].word});
  }
  return result;
}

}  // namespace phonoscope::recognition
