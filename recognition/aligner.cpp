// The aligner's public face: the decoding is done in the recogniser's module
// (recognition/module/), loaded on first use; the fallbacks and the placing of words the
// recogniser cannot align are done here.
#include "recognition/align.h"

#include "audio/audio.h"
#include "common/module.h"
#include "recognition/detail/aligner_module.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::recognition {
namespace {

const detail::AlignerModule& recogniser() { return common::module<detail::AlignerModule>("recognition"); }

void require16k(double rate_hz) {
  if (std::fabs(rate_hz - 16000.0) > 0.5)
    throw std::invalid_argument("the aligner needs 16 kHz audio (got " + std::to_string(int(rate_hz)) +
                                " Hz): resample first");
}

bool isVowel(const std::string& phone) {
  static const std::vector<std::string> vowels{"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER",
                                               "EY", "IH", "IY", "OW", "OY", "UH", "UW"};
  return std::find(vowels.begin(), vowels.end(), phone) != vowels.end();
}

double weight(const std::vector<std::string>& phones) {
  double w = 0;
  for (const std::string& p : phones) w += isVowel(p) ? 2 : 1;
  return std::max(w, 1.0);
}

// The speech the sound analysis finds: the stretches between its pauses.
std::vector<speechmap::PhoneInterval> speechStretches(const std::vector<float>& samples) {
  const audio::Analysis a = audio::analyse(audio::Audio{samples, 16000}, 100);
  std::vector<speechmap::PhoneInterval> speech;
  double from = 0;
  for (const audio::Interval& p : a.pauses) {
    if (p.start_s > from) speech.push_back({from, p.start_s, "", ""});
    from = std::max(from, p.end_s);
  }
  if (a.duration_s > from) speech.push_back({from, a.duration_s, "", ""});
  if (speech.empty()) speech.push_back({0, a.duration_s, "", ""});  // silence: spread over it all
  return speech;
}

// The time `share` (0..1) of the way through the stretches, counting speech only.
double timeAt(const std::vector<speechmap::PhoneInterval>& speech, double share) {
  double total = 0;
  for (const auto& s : speech) total += s.end_s - s.start_s;
  double left = share * total;
  for (const auto& s : speech) {
    if (left <= s.end_s - s.start_s) return s.start_s + left;
    left -= s.end_s - s.start_s;
  }
  return speech.back().end_s;
}

}  // namespace

const char* placementName(Placement placement) {
  switch (placement) {
    case Placement::Aligned: return "aligned";
    case Placement::AlignedFine: return "aligned at 5 ms";
    case Placement::Placed: return "placed";
  }
  return "";
}

std::string alignmentSummary(const Alignment& a) {
  const std::size_t n = a.words.size();
  const std::string words = std::to_string(n) + (n == 1 ? " word" : " words");
  if (n == 0) return "no words";
  switch (a.words.front().placement) {
    case Placement::Aligned: return words + " aligned";
    case Placement::AlignedFine: return words + " aligned at 5 ms frames (fast speech)";
    case Placement::Placed: break;
  }
  return "could not be aligned (does the transcript match the speech?): " + words +
         " placed over the speech in proportion to their phones";
}

Alignment placeWords(const std::vector<std::string>& words, const std::vector<std::vector<std::string>>& phones,
                     const std::vector<speechmap::PhoneInterval>& speech) {
  double total = 0;
  for (const auto& p : phones) total += weight(p);
  Alignment out;
  double done = 0;
  for (std::size_t w = 0; w < words.size(); ++w) {
    const double start = timeAt(speech, done / total);
    double within = done;
    for (const std::string& phone : phones[w]) {
      const double share = isVowel(phone) ? 2.0 : 1.0;
      out.phones.push_back({timeAt(speech, within / total), timeAt(speech, (within + share) / total), phone, words[w]});
      within += share;
    }
    done += weight(phones[w]);
    out.words.push_back({start, timeAt(speech, done / total), words[w], false, Placement::Placed});
  }
  return out;
}

Aligner::Aligner(const AlignOptions& options)
    : options_(options), decoder_(recogniser().open(options, detail::Search::Grammar)) {}

Aligner::~Aligner() {
  for (detail::Decoder* d : {decoder_, fine_, phones_, words_})
    if (d) recogniser().close(d);
}

Alignment Aligner::align(const std::vector<float>& samples, double rate_hz, const std::string& transcript) {
  require16k(rate_hz);
  const std::vector<std::string> words = transcriptWords(transcript);
  if (words.empty()) throw std::invalid_argument("the transcript has no words");
  Alignment out;
  if (recogniser().align(decoder_, samples, words, out)) return out;
  if (!fine_) {
    AlignOptions fine = options_;
    fine.frames_per_second = 2 * options_.frames_per_second;
    fine_ = recogniser().open(fine, detail::Search::Grammar);
  }
  if (recogniser().align(fine_, samples, words, out)) return out;
  std::vector<std::vector<std::string>> phones;
  std::vector<std::string> guessed;
  for (const std::string& w : words) {
    bool g = false;
    phones.push_back(recogniser().pronounce(decoder_, w, g).front());
    if (g && std::find(guessed.begin(), guessed.end(), w) == guessed.end()) guessed.push_back(w);
  }
  out = placeWords(words, phones, speechStretches(samples));
  out.guessed_words = guessed;
  for (WordInterval& w : out.words) w.guessed = std::find(guessed.begin(), guessed.end(), w.word) != guessed.end();
  return out;
}

std::vector<speechmap::PhoneInterval> Aligner::recognisePhones(const std::vector<float>& samples, double rate_hz) {
  require16k(rate_hz);
  if (!phones_) phones_ = recogniser().open(options_, detail::Search::PhoneLoop);
  return recogniser().phones(phones_, samples);
}

Alignment Aligner::recogniseWords(const std::vector<float>& samples, double rate_hz) {
  require16k(rate_hz);
  if (!words_) words_ = recogniser().open(options_, detail::Search::WordModel);
  std::string text;
  for (const std::string& w : recogniser().words(words_, samples)) text += w + " ";
  if (text.empty()) return {};
  return align(samples, rate_hz, text);
}

}  // namespace phonoscope::recognition
