// The recogniser's module (common/module.h): forced alignment with PocketSphinx. Every
// phone is decoded as a word of its own in a grammar of the exact word sequence (optional
// silences between), so the recogniser's segmentation gives the phone times directly.
#include "recognition/detail/aligner_module.h"

#include "common/module.h"

#include <pocketsphinx.h>
#include <sphinxbase/err.h>
#include <sphinxbase/fsg_model.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace phonoscope::recognition::detail {

struct Decoder;

namespace {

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

struct Decoder {
  cmd_ln_t* config = nullptr;
  ps_decoder_t* ps = nullptr;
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

namespace {

void requireFile(const std::string& path, const char* what) {
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + ": PocketSphinx " + what + " not found (install pocketsphinx-en-us)");
}

// The decoder's configuration. Wide beams for the grammar: one sentence, so the search
// stays small and always ends. No silence removal: it drops frames, and the phone times
// would shift. Cepstral mean normalisation over each utterance (batch), so that what was
// decoded before does not change the result: the same sound, the same phones. The phone
// loop with context-independent phones: ten times faster than triphones, and no worse.
cmd_ln_t* configure(const AlignOptions& o, Search search) {
  const std::string frate = std::to_string(search == Search::Grammar ? o.frames_per_second : 100);
  std::vector<std::string> args{"-hmm", o.model_dir, "-dict", o.dictionary, "-logfn", "/dev/null",
                                "-frate", frate, "-remove_silence", "no", "-cmn", "batch"};
  if (search == Search::Grammar)
    args.insert(args.end(), {"-bestpath", "no", "-beam", "1e-80", "-pbeam", "1e-80", "-wbeam", "1e-60"});
  if (search == Search::PhoneLoop)
    args.insert(args.end(), {"-allphone", o.phone_model, "-allphone_ci", "yes", "-backtrace", "yes", "-beam", "1e-20", "-pbeam", "1e-20",
                             "-lw", "2.0"});
  if (search == Search::WordModel) args.insert(args.end(), {"-lm", o.word_model});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return cmd_ln_parse_r(nullptr, ps_args(), int32(argv.size()), argv.data(), TRUE);
}

Decoder* openDecoder(const AlignOptions& options, Search search) {
  if (!std::filesystem::is_directory(options.model_dir))
    throw std::runtime_error(options.model_dir + ": PocketSphinx acoustic model not found (install pocketsphinx-en-us)");
  requireFile(options.dictionary, "pronunciation dictionary");
  if (search == Search::PhoneLoop) requireFile(options.phone_model, "phone language model");
  if (search == Search::WordModel) requireFile(options.word_model, "word language model");
  err_set_logfp(nullptr);
  auto decoder = std::make_unique<Decoder>();
  decoder->config = configure(options, search);
  if (decoder->config) decoder->ps = ps_init(decoder->config);
  if (!decoder->ps) throw std::runtime_error(options.model_dir + ": PocketSphinx cannot load the model");
  decoder->frame_rate = cmd_ln_int32_r(decoder->config, "-frate");
  // Frame k analyses the window [k / frate, k / frate + wlen]; the boundary between frames
  // k - 1 and k lies midway between their window centres, wlen / 2 - 1 / (2 frate) after
  // k / frate (7.8 ms for the en-us model at 100 frames a second), not at k / frate.
  const double window_s = cmd_ln_float32_r(decoder->config, "-wlen");
  decoder->frame_shift_s = std::max(0.0, window_s / 2 - 0.5 / decoder->frame_rate);
  return decoder.release();
}

void closeDecoder(Decoder* decoder) { delete decoder; }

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

std::vector<std::vector<std::string>> pronounce(Decoder* decoder, const std::string& word, bool& guessed) {
  std::vector<std::vector<std::string>> variants = decoder->pronunciations(word);
  guessed = variants.empty();
  if (guessed) variants.push_back(splitPhones(guessPronunciation(word)));
  return variants;
}

std::vector<int16> pcmOf(const std::vector<float>& samples) {
  std::vector<int16> pcm(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    pcm[i] = int16(std::lround(std::clamp(samples[i], -1.0f, 1.0f) * 32767.0f));
  return pcm;
}

// Decodes the samples with the decoder's current search; false when it reaches no end.
bool decode(Decoder& d, const std::vector<float>& samples) {
  const std::vector<int16> pcm = pcmOf(samples);
  ps_start_utt(d.ps);
  ps_process_raw(d.ps, pcm.data(), pcm.size(), FALSE, TRUE);
  ps_end_utt(d.ps);
  int32 score = 0;
  return ps_get_hyp(d.ps, &score) != nullptr;
}

// The decoded segments named `prefix`NAME as tokens NAME (upper case) with their times.
std::vector<Token> segments(Decoder& d, const std::string& prefix) {
  std::vector<Token> tokens;
  for (ps_seg_t* seg = ps_seg_iter(d.ps); seg; seg = ps_seg_next(seg)) {
    const std::string w = ps_seg_word(seg);
    if (w.rfind(prefix, 0) != 0 || w.empty() || w[0] == '<' || w[0] == '[' || w == "SIL" || w == "+NSN+" ||
        w == "+SPN+")
      continue;  // silence and fillers
    int sf = 0, ef = 0;
    ps_seg_frames(seg, &sf, &ef);
    std::string name = w.substr(prefix.size());
    for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
    tokens.push_back({name, sf / d.frame_rate + d.frame_shift_s, (ef + 1) / d.frame_rate + d.frame_shift_s});
  }
  return tokens;
}

std::vector<WordPlan> planOf(Decoder& d, const std::vector<std::string>& words, Alignment& result) {
  std::vector<WordPlan> plan;
  for (const std::string& word : words) {
    WordPlan w{word, false, pronounce(&d, word, w.guessed)};
    if (w.guessed && std::find(result.guessed_words.begin(), result.guessed_words.end(), word) ==
                         result.guessed_words.end())
      result.guessed_words.push_back(word);
    for (const auto& v : w.variants)
      for (const std::string& phone : v) d.addPhoneWord(phone);
    plan.push_back(std::move(w));
  }
  return plan;
}

bool align(Decoder* decoder, const std::vector<float>& samples, const std::vector<std::string>& words, Alignment& out) {
  Decoder& d = *decoder;
  Alignment result;
  const std::vector<WordPlan> plan = planOf(d, words, result);
  fsg_model_t* fsg = sentenceGrammar(plan, ps_get_logmath(d.ps));
  const bool set = ps_set_fsg(d.ps, "phonoscope_align", fsg) == 0 && ps_set_search(d.ps, "phonoscope_align") == 0;
  fsg_model_free(fsg);  // the search holds its own reference
  if (!set) throw std::runtime_error("pocketsphinx: cannot build the alignment grammar");
  if (!decode(d, samples)) return false;
  const std::vector<Token> tokens = segments(d, "ph_");
  const std::vector<int> chosen = chosenVariants(plan, tokens);
  const Placement placement = d.frame_rate > 100 ? Placement::AlignedFine : Placement::Aligned;
  std::size_t t = 0;
  for (std::size_t w = 0; w < plan.size(); ++w) {
    const std::size_t n = plan[w].variants[chosen[w]].size();
    result.words.push_back({tokens[t].start_s, tokens[t + n - 1].end_s, plan[w].word, plan[w].guessed, placement});
    for (std::size_t i = 0; i < n; ++i, ++t)
      result.phones.push_back({tokens[t].start_s, tokens[t].end_s, tokens[t].phone, plan[w].word});
  }
  out = std::move(result);
  return true;
}

std::vector<speechmap::PhoneInterval> phones(Decoder* decoder, const std::vector<float>& samples) {
  std::vector<speechmap::PhoneInterval> out;
  if (!decode(*decoder, samples)) return out;
  for (const Token& t : segments(*decoder, "")) out.push_back({t.start_s, t.end_s, t.phone, ""});
  return out;
}

std::vector<std::string> words(Decoder* decoder, const std::vector<float>& samples) {
  std::vector<std::string> out;
  if (!decode(*decoder, samples)) return out;
  for (const Token& t : segments(*decoder, "")) {
    std::string w = t.phone;
    for (char& c : w) c = char(std::tolower(static_cast<unsigned char>(c)));
    const std::size_t variant = w.find('(');  // "word(2)": the second pronunciation
    out.push_back(w.substr(0, variant));
  }
  return out;
}

const AlignerModule kModule{openDecoder, closeDecoder, pronounce, align, phones, words};

}  // namespace
}  // namespace phonoscope::recognition::detail

PHONOSCOPE_MODULE(recognition, phonoscope::recognition::detail::kModule)
