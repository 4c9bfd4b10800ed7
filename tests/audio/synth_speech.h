// Synthetic speech with exact phoneme timings for the audio tests: espeak-ng speaks a text
// and its phoneme events say when each phoneme starts (espeakEVENT_PHONEME).
#pragma once

#include <string>
#include <vector>

#include "audio/audio.h"

namespace phonoscope::audio::test {

struct Phone {
  std::string name;  // espeak-ng phoneme mnemonic, "_" family for pauses
  double start_s = 0, end_s = 0;
  bool vowel() const;  // a syllable nucleus (vowel, diphthong or syllabic consonant)
  bool pause() const { return !name.empty() && name[0] == '_'; }
};

struct Speech {
  Audio audio;
  std::vector<Phone> phones;
  std::vector<double> sentence_starts_s;  // espeakEVENT_SENTENCE times
};

// Speaks `text` with an espeak-ng voice ("en-us", "en-us+f3", ...) at `words_per_minute`.
Speech synthesise(const std::string& text, const std::string& voice = "en-us",
                  int words_per_minute = 170);

// Syllables in a transcript: the vowels of espeak-ng's pronunciation of it.
int syllableCount(const std::string& text);

// Writes the speech as 16-bit WAV (libsndfile) for the command-line tests.
void writeWav(const std::string& path, const Speech& speech);

}  // namespace phonoscope::audio::test
