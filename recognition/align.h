// Phone timings from the sound with PocketSphinx (Debian's 0.8+5prealpha and its US English
// model).
//
// Forced alignment of a transcript: every phone is decoded as a word of its own in a
// grammar of the exact word sequence (optional silences between), so the recogniser's
// segmentation gives the phone times directly. It does not give up: a sentence the model's
// 10 ms frames cannot follow (fast speech: its three-state phones need 30 ms each) is
// aligned again at 5 ms frames, and words that still cannot be aligned are placed over the
// speech the sound analysis finds, in proportion to their phones.
//
// Recognition without a transcript: the phones themselves (PocketSphinx's phone loop with
// the model's phone language model), or the words (its word language model), then aligned.
//
// Uses: speechmap (the phone timing type), audio (the speech stretches), common;
// PocketSphinx in the module (recognition/module/).
#pragma once

#include "speechmap/phonemes.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace phonoscope::recognition {

namespace detail {
struct Decoder;
}

struct AlignOptions {
  std::string model_dir = "/usr/share/pocketsphinx/model/en-us/en-us";  // 16 kHz acoustic model
  std::string dictionary = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
  std::string phone_model = "/usr/share/pocketsphinx/model/en-us/en-us-phone.lm.bin";  // phone loop
  std::string word_model = "/usr/share/pocketsphinx/model/en-us/en-us.lm.bin";         // words
  int frames_per_second = 100;  // the first attempt's frame rate (the model's own); 200 next
};

// How a word got its times.
enum class Placement {
  Aligned,      // forced alignment at the model's 10 ms frames
  AlignedFine,  // forced alignment at 5 ms frames (the sentence was too fast for 10 ms)
  Placed,       // not aligned: placed over the speech found in the sound
};
const char* placementName(Placement placement);  // "aligned", "aligned at 5 ms", "placed"

struct WordInterval {
  double start_s = 0.0, end_s = 0.0;
  std::string word;
  bool guessed = false;  // not in the dictionary: pronounced by letter-to-sound rules
  Placement placement = Placement::Aligned;
};

struct Alignment {
  std::vector<speechmap::PhoneInterval> phones;  // ARPAbet, no stress digits, silences left out
  std::vector<WordInterval> words;
  std::vector<std::string> guessed_words;  // distinct words whose pronunciation was guessed
};

// One line saying how the words were placed: "6 words aligned", "aligned at 5 ms frames
// (fast speech)", or "could not be aligned: 6 words placed over the speech".
std::string alignmentSummary(const Alignment& alignment);

// The limits of a transcript: words of at most 100 letters or digits, at most 10,000 of
// them (about an hour of speech).
inline constexpr std::size_t kMaxWordLetters = 100;
inline constexpr std::size_t kMaxTranscriptWords = 10000;

// The words of a transcript as the dictionary spells them: lower case, punctuation
// dropped (inner apostrophes kept), hyphenated words split, whole numbers spelt out.
// Throws "name: word 'abc...' has more than 100 letters, the limit of a word", "name: more
// than 10000 words, the limit of a transcript" or "name: not UTF-8 text".
std::vector<std::string> transcriptWords(const std::string& transcript, const std::string& name = "transcript");

// A pronunciation for a word the dictionary lacks, from simple English letter-to-sound
// rules (ARPAbet phones separated by spaces). Crude, but always a pronunciation.
std::string guessPronunciation(const std::string& word);

// Words spread over speech stretches (seconds), in order, each as long as its share of
// the phones (vowels count twice), its phones spread the same way within it. For
// transcripts the recogniser cannot align.
Alignment placeWords(const std::vector<std::string>& words, const std::vector<std::vector<std::string>>& phones,
                     const std::vector<speechmap::PhoneInterval>& speech);

class Aligner {
 public:
  // Loads the model and dictionary; throws std::runtime_error naming what is missing.
  explicit Aligner(const AlignOptions& options = {});
  ~Aligner();
  Aligner(const Aligner&) = delete;
  Aligner& operator=(const Aligner&) = delete;

  // Aligns `transcript` to mono samples (-1..1) at 16 kHz, falling back as the header says;
  // throws std::invalid_argument for another rate or a transcript with no words.
  Alignment align(const std::vector<float>& samples, double rate_hz, const std::string& transcript);

  // The phones recognised in the samples (no transcript): the phone loop.
  std::vector<speechmap::PhoneInterval> recognisePhones(const std::vector<float>& samples, double rate_hz);
  // The words recognised (the word language model), aligned: an Alignment as above.
  Alignment recogniseWords(const std::vector<float>& samples, double rate_hz);

 private:
  AlignOptions options_;
  detail::Decoder* decoder_;                // 10 ms frames
  detail::Decoder* fine_ = nullptr;         // 5 ms frames, opened when a sentence needs it
  detail::Decoder* phones_ = nullptr;       // the phone loop, opened on first use
  detail::Decoder* words_ = nullptr;        // the word model, opened on first use
};

}  // namespace phonoscope::recognition
