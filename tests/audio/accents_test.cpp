// Accents, pauses, voicing and the opening estimate on synthetic speech, scored against
// the phoneme timings espeak-ng reports while it speaks (the analysis never sees them).
#include "audio/audio.h"
#include "common/frames.h"
#include "synth_speech.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace phonoscope::audio {
namespace {

using test::Phone;
using test::Speech;

constexpr double kTolerance_s = 0.050;

const char* const kTexts[] = {
    "And now for something completely different. The quick brown fox jumps over the lazy "
    "dog. Peter Piper picked a peck of pickled peppers. She sells sea shells by the sea "
    "shore. How much wood would a woodchuck chuck? My mother made marmalade on Monday "
    "morning. Open the window, and let the fresh air in.",
    "I would like to buy a ticket to Edinburgh, please. Yesterday it rained all afternoon, "
    "so we stayed inside and played cards. Nobody knows whether the meeting will happen on "
    "Thursday or Friday. Remember to water the tomatoes every evening."};
const char* const kVoices[] = {"en-us", "en-us+f3", "en"};

double middle(const Phone& p) { return (p.start_s + p.end_s) / 2; }

// Vowel nuclei (vowel midpoints) matched one-to-one to accents within the tolerance,
// closest pairs first.
struct Scores {
  int vowels = 0, accents = 0, hits = 0;
};

Scores scoreNuclei(const std::vector<Phone>& phones, const std::vector<Accent>& accents) {
  std::vector<double> nuclei;
  for (const Phone& p : phones)
    if (p.vowel()) nuclei.push_back(middle(p));
  struct Pair {
    double distance;
    size_t nucleus, accent;
  };
  std::vector<Pair> pairs;
  for (size_t n = 0; n < nuclei.size(); ++n)
    for (size_t a = 0; a < accents.size(); ++a) {
      double d = std::abs(nuclei[n] - accents[a].time_s);
      if (d <= kTolerance_s) pairs.push_back({d, n, a});
    }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& x, const Pair& y) { return x.distance < y.distance; });
  std::vector<bool> nucleus_used(nuclei.size()), accent_used(accents.size());
  Scores s{static_cast<int>(nuclei.size()), static_cast<int>(accents.size()), 0};
  for (const Pair& p : pairs) {
    if (nucleus_used[p.nucleus] || accent_used[p.accent]) continue;
    nucleus_used[p.nucleus] = accent_used[p.accent] = true;
    ++s.hits;
  }
  return s;
}

// Pauses between sentences: the runs of espeak pause phonemes in which a sentence starts
// (commas make shorter pauses inside sentences; those are not scored).
std::vector<Interval> sentencePauses(const Speech& speech) {
  std::vector<Interval> out;
  const std::vector<Phone>& phones = speech.phones;
  for (size_t i = 1; i < phones.size(); ++i) {
    if (!phones[i].pause() || phones[i - 1].pause()) continue;
    size_t j = i;
    while (j + 1 < phones.size() && phones[j + 1].pause()) ++j;
    if (j + 1 == phones.size()) break;  // the end of the text
    Interval run{phones[i].start_s, phones[j].end_s};
    for (double start_s : speech.sentence_starts_s)
      if (start_s >= run.start_s && start_s <= run.end_s + 0.002) {
        out.push_back(run);
        break;
      }
  }
  return out;
}

const Interval* overlapping(const std::vector<Interval>& intervals, const Interval& x) {
  for (const Interval& i : intervals)
    if (i.end_s > x.start_s && i.start_s < x.end_s) return &i;
  return nullptr;
}

bool inside(const std::vector<Interval>& intervals, double t) {
  for (const Interval& i : intervals)
    if (i.start_s <= t && t <= i.end_s) return true;
  return false;
}

TEST(AccentsOnSyntheticSpeech, VowelNucleiFoundWithin50ms) {
  Scores total;
  for (const char* text : kTexts)
    for (const char* voice : kVoices) {
      Speech speech = test::synthesise(text, voice);
      Scores s = scoreNuclei(speech.phones, analyse(speech.audio, 25).accents);
      std::printf("  %-9s %3d vowels %3d accents: %5.1f %% found, %4.1f %% spurious\n", voice,
                  s.vowels, s.accents, 100.0 * s.hits / s.vowels,
                  100.0 * (s.accents - s.hits) / s.accents);
      total.vowels += s.vowels;
      total.accents += s.accents;
      total.hits += s.hits;
    }
  double found = double(total.hits) / total.vowels;
  double spurious = double(total.accents - total.hits) / total.accents;
  std::printf("all: %d vowels, %d accents: %.1f %% found, %.1f %% spurious\n", total.vowels,
              total.accents, 100 * found, 100 * spurious);
  ASSERT_GT(total.vowels, 300);
  EXPECT_GE(found, 0.85);
  EXPECT_LE(spurious, 0.15);
}

// The onset of an accent's syllable lies among the consonants before its vowel: after the
// previous vowel or pause (less 20 ms) and no later than 20 ms into the vowel.
TEST(AccentsOnSyntheticSpeech, OnsetsPrecedeTheirVowels) {
  int scored = 0, within = 0;
  for (const char* text : kTexts) {
    Speech speech = test::synthesise(text);
    const std::vector<Phone>& phones = speech.phones;
    for (const Accent& accent : analyse(speech.audio, 25).accents) {
      EXPECT_LE(accent.onset_s, accent.time_s);
      size_t vowel = phones.size();
      for (size_t k = 0; k < phones.size(); ++k)
        if (phones[k].vowel() && std::abs(middle(phones[k]) - accent.time_s) <= kTolerance_s &&
            (vowel == phones.size() || std::abs(middle(phones[k]) - accent.time_s) <
                                           std::abs(middle(phones[vowel]) - accent.time_s)))
          vowel = k;
      if (vowel == phones.size()) continue;
      double previous_end = 0;
      for (size_t k = vowel; k-- > 0;)
        if (phones[k].vowel() || phones[k].pause()) {
          previous_end = phones[k].end_s;
          break;
        }
      ++scored;
      within +=
          accent.onset_s >= previous_end - 0.02 && accent.onset_s <= phones[vowel].start_s + 0.02;
    }
  }
  std::printf("%d of %d onsets among the consonants before their vowel\n", within, scored);
  ASSERT_GT(scored, 100);
  EXPECT_GE(within, 0.9 * scored);
}

TEST(AccentsOnSyntheticSpeech, SentencePausesFoundWithin50ms) {
  double worst = 0, total = 0;
  int count = 0;
  for (const char* text : kTexts)
    for (const char* voice : kVoices) {
      Speech speech = test::synthesise(text, voice);
      Analysis a = analyse(speech.audio, 25);
      for (const Interval& truth : sentencePauses(speech)) {
        const Interval* found = overlapping(a.pauses, truth);
        ASSERT_NE(found, nullptr) << voice << ": no pause at " << truth.start_s << " s";
        double start_error = std::abs(found->start_s - truth.start_s);
        double end_error = std::abs(found->end_s - truth.end_s);
        double error = std::max(start_error, end_error);
        total += start_error + end_error;
        EXPECT_LE(error, kTolerance_s) << voice << ": pause " << truth.start_s << "-" << truth.end_s
                                       << " found as " << found->start_s << "-" << found->end_s;
        worst = std::max(worst, error);
        ++count;
      }
      for (const Phone& p : speech.phones)
        if (p.vowel()) {
          EXPECT_FALSE(inside(a.pauses, middle(p))) << voice << ": " << p.start_s;
        }
    }
  std::printf("%d sentence pauses, boundary error mean %.1f ms, worst %.1f ms\n", count,
              1000 * total / (2 * count), 1000 * worst);
  EXPECT_EQ(count, 3 * (6 + 3));  // three voices, six and three sentence breaks
}

TEST(AccentsOnSyntheticSpeech, VowelsAreVoicedAndVoicelessFricativesAreNot) {
  Speech speech = test::synthesise(kTexts[0]);
  Analysis a = analyse(speech.audio, 25);
  int vowels = 0, voiced_vowels = 0, fricatives = 0, voiced_fricatives = 0;
  for (const Phone& p : speech.phones) {
    if (p.vowel()) {
      ++vowels;
      voiced_vowels += inside(a.voiced, middle(p));
    }
    if (p.name == "s" || p.name == "S" || p.name == "f" || p.name == "T") {
      ++fricatives;
      voiced_fricatives += inside(a.voiced, middle(p));
    }
  }
  ASSERT_GT(fricatives, 10);
  EXPECT_GE(voiced_vowels, 0.95 * vowels);
  EXPECT_LE(voiced_fricatives, 0.25 * fricatives);
}

TEST(AccentsOnSyntheticSpeech, AccentsDoNotDependOnLevel) {
  Speech speech = test::synthesise(kTexts[0]);
  Analysis loud = analyse(speech.audio, 25);
  for (float& x : speech.audio.samples) x *= 0.02f;  // -34 dB
  Analysis quiet = analyse(speech.audio, 25);
  ASSERT_EQ(loud.accents.size(), quiet.accents.size());
  for (size_t i = 0; i < loud.accents.size(); ++i) {
    EXPECT_NEAR(loud.accents[i].time_s, quiet.accents[i].time_s, 0.011);
    EXPECT_NEAR(loud.accents[i].strength, quiet.accents[i].strength, 0.05);
  }
  EXPECT_EQ(loud.pauses.size(), quiet.pauses.size());
}

TEST(AccentsOnSyntheticSpeech, LeadingSilenceDelaysAccentsAndIsAPause) {
  Speech speech = test::synthesise(kTexts[1]);
  Analysis plain = analyse(speech.audio, 25);
  const double lead_s = 0.8;
  Audio delayed = speech.audio;
  delayed.samples.insert(delayed.samples.begin(), size_t(lead_s * delayed.rate_hz), 0.0f);
  Analysis shifted = analyse(delayed, 25);
  ASSERT_EQ(plain.accents.size(), shifted.accents.size());
  for (size_t i = 0; i < plain.accents.size(); ++i)
    EXPECT_NEAR(shifted.accents[i].time_s, plain.accents[i].time_s + lead_s, 0.011);
  ASSERT_FALSE(shifted.pauses.empty());
  EXPECT_EQ(shifted.pauses[0].start_s, 0.0);
  EXPECT_NEAR(shifted.pauses[0].end_s, lead_s, kTolerance_s);
}

TEST(AccentsOnSyntheticSpeech, AccentsSurviveNoiseAt20dB) {
  Speech speech = test::synthesise(kTexts[0]);
  double power = 0;
  for (float x : speech.audio.samples) power += x * x;
  power /= speech.audio.samples.size();
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0, static_cast<float>(std::sqrt(power / 100)));
  for (float& x : speech.audio.samples) x += noise(random);
  Scores s = scoreNuclei(speech.phones, analyse(speech.audio, 25).accents);
  EXPECT_GE(s.hits, 0.85 * s.vowels);
  EXPECT_LE(s.accents - s.hits, 0.15 * s.accents);
}

TEST(AccentsOnSyntheticSpeech, FramesFollowTheFrameRate) {
  Speech speech = test::synthesise(kTexts[0]);
  Analysis at25 = analyse(speech.audio, 25);
  for (double fps : {24.0, 30.0}) {
    Analysis a = analyse(speech.audio, fps);
    ASSERT_EQ(a.accents.size(), at25.accents.size());
    EXPECT_EQ(static_cast<int>(a.opening.size()),
              static_cast<int>(std::ceil(speech.audio.duration_s() * fps)));
    for (size_t i = 0; i < a.accents.size(); ++i) {
      EXPECT_DOUBLE_EQ(a.accents[i].time_s, at25.accents[i].time_s);
      // Frame n spans [n / fps, (n + 1) / fps).
      EXPECT_LE(a.accents[i].frame / fps, a.accents[i].time_s + 1e-9);
      EXPECT_LT(a.accents[i].time_s, (a.accents[i].frame + 1) / fps);
    }
  }
}

TEST(AccentsOnSyntheticSpeech, OpeningIsWideOnVowelsAndShutOnBilabialsAndPauses) {
  Speech speech = test::synthesise(kTexts[0]);
  const double fps = 25;
  Analysis a = analyse(speech.audio, fps);
  auto openingAt = [&](double t) { return a.opening[phonoscope::common::frameAt(t, fps)]; };
  double vowels = 0, bilabials = 0;
  int nv = 0, nb = 0;
  for (const Phone& p : speech.phones) {
    if (p.vowel()) vowels += openingAt(middle(p)), ++nv;
    if (p.name == "m" || p.name == "b" || p.name == "p") bilabials += openingAt(middle(p)), ++nb;
  }
  ASSERT_GT(nb, 10);
  std::printf("mean opening: vowels %.2f, m b p %.2f\n", vowels / nv, bilabials / nb);
  EXPECT_GT(vowels / nv, bilabials / nb + 0.2);
  for (double v : a.opening) ASSERT_TRUE(v >= 0 && v <= 1);
  for (const Interval& p : sentencePauses(speech))
    for (double t = p.start_s + 0.08; t < p.end_s - 0.08; t += 1 / fps)
      EXPECT_LT(openingAt(t), 0.05);
}

TEST(AnalyseArguments, RefusesMeaninglessArguments) {
  Audio tone{std::vector<float>(16000, 0.1f), 16000};
  EXPECT_THROW(analyse(tone, 0), std::invalid_argument);
  EXPECT_THROW(analyse(Audio{{}, 16000}, 25), std::invalid_argument);
  EXPECT_THROW(analyse(Audio{tone.samples, 10}, 25), std::invalid_argument);
  AnalysisOptions empty_band;
  empty_band.vowel_high_hz = empty_band.vowel_low_hz;
  EXPECT_THROW(analyse(tone, 25, empty_band), std::invalid_argument);
}

TEST(AccentsOnSyntheticSpeech, AnalysisIsDeterministic) {
  Speech speech = test::synthesise(kTexts[1]);
  EXPECT_EQ(analysisJson(analyse(speech.audio, 25)), analysisJson(analyse(speech.audio, 25)));
}

}  // namespace
}  // namespace phonoscope::audio
