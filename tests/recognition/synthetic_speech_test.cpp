// Alignment and recognition on espeak-ng's speech, against the synthesiser's own phone
// times (tests/audio/synth_speech.h): ordinary sentences in espeak-ng's default voice and
// speed, which the model's 10 ms frames cannot always follow.
#include "recognition/align.h"

#include "../audio/synth_speech.h"
#include "audio/audio.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
namespace recognition = phonoscope::recognition;
namespace synth = phonoscope::audio::test;

namespace {

bool modelInstalled() { return fs::is_directory(recognition::AlignOptions{}.model_dir); }

recognition::Aligner& aligner() {
  static recognition::Aligner instance;
  return instance;
}

// Ordinary sentences, many bilabials among them; none is tuned to the aligner.
const char* const kSentences[] = {
    "Bob, please move my blue map.",
    "The quick brown fox jumps over the lazy dog.",
    "I will meet you at the bus stop at seven.",
    "Maybe we can take a break for lunch.",
    "My brother bought a maple table in Boston.",
    "Please remember to buy some milk and bread.",
    "She kept the money in a purple purse.",
    "We had a picnic by the lake last summer.",
    "The map was pinned above the bed.",
    "Put the empty box back on the top shelf.",
};

bool isBilabial(const std::string& phone) { return phone == "p" || phone == "b" || phone == "m"; }
bool isArpabetBilabial(const std::string& phone) { return phone == "P" || phone == "B" || phone == "M"; }

// The speech's first and last non-pause phone times.
std::pair<double, double> speechSpan(const synth::Speech& speech) {
  double start = 1e9, end = 0;
  for (const synth::Phone& p : speech.phones)
    if (!p.pause()) start = std::min(start, p.start_s), end = std::max(end, p.end_s);
  return {start, end};
}

}  // namespace

TEST(SyntheticSpeech, DefaultVoiceSentencesAlignAndTheirBilabialsLandOnTheSynthesisersOwn) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  int aligned = 0, bilabials = 0, found = 0;
  double error_sum = 0;
  for (const char* text : kSentences) {
    const synth::Speech speech = synth::synthesise(text, "en", 175);  // espeak-ng's defaults
    const phonoscope::audio::Audio sound = phonoscope::audio::resample(speech.audio, 16000);
    const recognition::Alignment al = aligner().align(sound.samples, sound.rate_hz, text);
    ASSERT_EQ(al.words.size(), recognition::transcriptWords(text).size()) << text;
    const bool all_aligned = std::none_of(al.words.begin(), al.words.end(), [](const recognition::WordInterval& w) {
      return w.placement == recognition::Placement::Placed;
    });
    aligned += all_aligned;
    for (const synth::Phone& p : speech.phones) {
      if (!isBilabial(p.name)) continue;
      ++bilabials;
      double nearest = 1e9;
      for (const auto& q : al.phones)
        if (isArpabetBilabial(q.phone)) nearest = std::min(nearest, std::abs(q.start_s - p.start_s));
      if (nearest <= 0.05) ++found, error_sum += nearest;
    }
  }
  std::printf("aligned %d of %zu sentences; %d of %d bilabials within 50 ms (mean %.0f ms)\n", aligned,
              std::size(kSentences), found, bilabials, 1000 * error_sum / std::max(1, found));
  EXPECT_EQ(aligned, int(std::size(kSentences))) << "every sentence aligned, none placed";
  EXPECT_GE(found, 0.8 * bilabials) << "the closures where the synthesiser put them";
}

TEST(SyntheticSpeech, AnUnspokenTranscriptIsPlacedOverTheSpeechAndSaidSo) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  const synth::Speech speech = synth::synthesise("Go forward ten meters.", "en-us", 170);
  const phonoscope::audio::Audio sound = phonoscope::audio::resample(speech.audio, 16000);
  const std::string other = "she sells sea shells on the shore and the moon";
  const recognition::Alignment al = aligner().align(sound.samples, sound.rate_hz, other);
  ASSERT_EQ(al.words.size(), recognition::transcriptWords(other).size());
  const auto [start, end] = speechSpan(speech);
  EXPECT_NEAR(al.words.front().start_s, start, 0.15) << "over the speech, from its start";
  EXPECT_NEAR(al.words.back().end_s, end, 0.15) << "to its end";
  for (std::size_t i = 1; i < al.words.size(); ++i) EXPECT_LE(al.words[i - 1].end_s, al.words[i].start_s + 1e-9);
  EXPECT_FALSE(recognition::alignmentSummary(al).empty());
}

TEST(SyntheticSpeech, RecognisedPhonesCoverTheSpeech) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  for (const char* text : kSentences) {
    const synth::Speech speech = synth::synthesise(text, "en-us", 170);
    const phonoscope::audio::Audio sound = phonoscope::audio::resample(speech.audio, 16000);
    const auto phones = aligner().recognisePhones(sound.samples, sound.rate_hz);
    ASSERT_FALSE(phones.empty()) << text;
    const auto [start, end] = speechSpan(speech);
    double covered = 0;
    for (const auto& p : phones) {
      EXPECT_GE(p.start_s, start - 0.15) << text << ": no phone in the silence before";
      EXPECT_LE(p.end_s, end + 0.15) << text << ": nor after";
      covered += std::max(0.0, std::min(p.end_s, end) - std::max(p.start_s, start));
    }
    EXPECT_GT(covered, 0.4 * (end - start)) << text << ": phones over most of the speech (silences dropped)";
  }
}
