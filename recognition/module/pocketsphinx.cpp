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

namespace {

Decoder* openDecoder(const AlignOptions& options) {
  auto decoder_ = std::make_unique<Decoder>();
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
  return decoder_.release();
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

Alignment align(Decoder* decoder, const std::vector<float>& samples, double rate_hz, const std::string& transcript) {
  if (std::fabs(rate_hz - 16000.0) > 0.5)
    throw std::invalid_argument("the aligner needs 16 kHz audio (got " +
                                std::to_string(int(rate_hz)) + " Hz): resample first");
  Decoder& d = *decoder;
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

const AlignerModule kModule{openDecoder, closeDecoder, align};

}  // namespace
}  // namespace phonoscope::recognition::detail

PHONOSCOPE_MODULE(recognition, phonoscope::recognition::detail::kModule)
