// Forced alignment of a transcript to speech with PocketSphinx (Debian's 0.8+5prealpha and
// its US English model): the known words, each phone with its start and end time. Every
// phone is decoded as a word of its own in a grammar of the exact word sequence (optional
// silences between), so the recogniser's segmentation gives the phone times directly.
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
};

struct WordInterval {
  double start_s = 0.0, end_s = 0.0;
  std::string word;
  bool guessed = false;  // not in the dictionary: pronounced by letter-to-sound rules
};

struct Alignment {
  std::vector<speechmap::PhoneInterval> phones;      // ARPAbet, no stress digits, silences left out
  std::vector<WordInterval> words;
  std::vector<std::string> guessed_words; // distinct words whose pronunciation was guessed
};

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

class Aligner {
 public:
  // Loads the model and dictionary; throws std::runtime_error naming what is missing.
  explicit Aligner(const AlignOptions& options = {});
  ~Aligner();
  Aligner(const Aligner&) = delete;
  Aligner& operator=(const Aligner&) = delete;

  // Aligns `transcript` to mono samples (-1..1) at 16 kHz; throws std::invalid_argument
  // for another rate or an empty transcript, std::runtime_error when decoding fails.
  Alignment align(const std::vector<float>& samples, double rate_hz,
                  const std::string& transcript);

 private:
  detail::Decoder* decoder_;  // the recogniser module's
};

}  // namespace phonoscope::recognition
