// PocketSphinx forced alignment on real speech: the GRID clips (audio extracted with
// ffmpeg) and pocketsphinx-testdata recordings. Checks word order and coverage against
// the audio's energy, and that bilabial closures fall where the sound is quiet.
#include "recognition/align.h"

#include "audio/audio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

namespace sm = phonoscope::speechmap;
namespace fs = std::filesystem;
namespace recognition = phonoscope::recognition;

namespace {

bool modelInstalled() { return fs::is_directory(recognition::AlignOptions{}.model_dir); }

recognition::Aligner& aligner() {
  static recognition::Aligner instance;
  return instance;
}

// RMS of the samples between two times.
double rms(const phonoscope::audio::Audio& a, double from_s, double to_s) {
  const std::size_t i0 = std::size_t(std::max(0.0, from_s) * a.rate_hz);
  const std::size_t i1 = std::min(a.samples.size(), std::size_t(to_s * a.rate_hz));
  double sum = 0;
  for (std::size_t i = i0; i < i1; ++i) sum += a.samples[i] * a.samples[i];
  return i1 > i0 ? std::sqrt(sum / double(i1 - i0)) : 0.0;
}

// The clip's sound as 16 kHz mono, through a temporary WAV made by ffmpeg.
phonoscope::audio::Audio gridAudio(const std::string& clip) {
  const fs::path wav = fs::temp_directory_path() /
                       ("phonoscope_align_" + clip + std::to_string(::getpid()) + ".wav");
  const std::string command = "ffmpeg -nostdin -loglevel error -y -i '" + std::string(PHONOSCOPE_SHARED_DIR) +
                              "/corpora/grid/" + clip + ".mpg' -vn -ac 1 -ar 16000 -c:a pcm_s16le '" +
                              wav.string() + "'";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("ffmpeg failed on " + clip);
  phonoscope::audio::Audio a = phonoscope::audio::readAudio(wav.string());
  fs::remove(wav);
  return a;
}

void expectWellFormed(const recognition::Alignment& al, const std::vector<std::string>& words) {
  ASSERT_EQ(al.words.size(), words.size());
  for (std::size_t i = 0; i < words.size(); ++i) {
    EXPECT_EQ(al.words[i].word, words[i]);
    EXPECT_LT(al.words[i].start_s, al.words[i].end_s);
    if (i) {
      EXPECT_LE(al.words[i - 1].end_s, al.words[i].start_s + 1e-9) << "words in order";
    }
  }
  for (std::size_t i = 0; i < al.phones.size(); ++i) {
    EXPECT_GE(al.phones[i].end_s - al.phones[i].start_s, 0.03 - 1e-9) << "3 frames at least";
    if (i) {
      EXPECT_LE(al.phones[i - 1].end_s, al.phones[i].start_s + 1e-9);
    }
  }
}

// Speech lies inside the aligned span: the sound before and after it is much quieter.
void expectCoversSpeech(const recognition::Alignment& al, const phonoscope::audio::Audio& a) {
  const double start = al.words.front().start_s, end = al.words.back().end_s;
  const double inside = rms(a, start, end);
  if (start > 0.1) {
    EXPECT_LT(rms(a, 0, start - 0.05), 0.25 * inside) << "before the first word";
  }
  if (a.duration_s() - end > 0.1) {
    EXPECT_LT(rms(a, end + 0.05, a.duration_s()), 0.25 * inside) << "after the last word";
  }
}

struct GridClip {
  const char* name;
  const char* sentence;
};
const GridClip kGrid[] = {{"bbaf2n", "bin blue at f two now"},
                          {"lbax4n", "lay blue at x four now"},
                          {"pwij3p", "place white in j three please"},
                          {"sbwe5n", "set blue with e five now"},
                          {"swiz3n", "set white in z three now"}};

}  // namespace

TEST(Transcript, WordsAreNormalised) {
  EXPECT_EQ(recognition::transcriptWords("Bin blue, at F 2 now!"),
            (std::vector<std::string>{"bin", "blue", "at", "f", "two", "now"}));
  EXPECT_EQ(recognition::transcriptWords("Don't stop -- well-known 'quotes'"),
            (std::vector<std::string>{"don't", "stop", "well", "known", "quotes"}));
  EXPECT_EQ(recognition::transcriptWords("1984 and 21"),
            (std::vector<std::string>{"one", "thousand", "nine", "hundred", "eighty", "four",
                                      "and", "twenty", "one"}));
  EXPECT_TRUE(recognition::transcriptWords(" ... ").empty());
}

// A 300,000-letter word cost the aligner 1.3 GB; a 300,000-digit number was 300,000 words.
TEST(Transcript, WordsAndTranscriptsPastTheLimitsAreRefusedSayingSo) {
  const auto error = [](const std::string& text) {
    try {
      recognition::transcriptWords(text, "said.txt");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(recognition::transcriptWords(std::string(100, 'a')).size(), 1u);
  EXPECT_EQ(error("hello " + std::string(300000, 'a')),
            "said.txt: word 'aaaaaaaaaaaaaaaaaaaa...' has more than 100 letters, the limit of a word");
  EXPECT_EQ(error(std::string(101, '7')),
            "said.txt: word '77777777777777777777...' has more than 100 letters, the limit of a word");
  std::string many;
  for (int i = 0; i <= 10000; ++i) many += "no ";
  EXPECT_EQ(error(many), "said.txt: more than 10000 words, the limit of a transcript");
  EXPECT_EQ(error("caf\xC3"), "said.txt: not UTF-8 text");
}

TEST(Transcript, GuessedPronunciationsUseTheDictionaryPhoneSet) {
  const std::set<std::string> arpabet{"AA", "AE", "AH", "AO", "AW", "AY", "B",  "CH", "D",  "DH",
                                      "EH", "ER", "EY", "F",  "G",  "HH", "IH", "IY", "JH", "K",
                                      "L",  "M",  "N",  "NG", "OW", "OY", "P",  "R",  "S",  "SH",
                                      "T",  "TH", "UH", "UW", "V",  "W",  "Y",  "Z",  "ZH"};
  for (const char* word : {"phonoscope", "blorptastic", "xyzzy", "qwghlm", "e", "knight's", "cat"}) {
    std::istringstream phones(recognition::guessPronunciation(word));
    int n = 0;
    for (std::string p; phones >> p; ++n) EXPECT_TRUE(arpabet.count(p)) << word << ": " << p;
    EXPECT_GT(n, 0) << word;
  }
  EXPECT_EQ(recognition::guessPronunciation("cat"), "K AE T");
  EXPECT_EQ(recognition::guessPronunciation("ship"), "SH IH P");
  EXPECT_EQ(recognition::guessPronunciation("face"), "F AE S");
}

TEST(Align, GridClipsWordsInOrderCoveringTheSpeech) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  if (!fs::is_directory(PHONOSCOPE_SHARED_DIR "/corpora/grid")) GTEST_SKIP() << "GRID clips absent";
  for (const GridClip& clip : kGrid) {
    SCOPED_TRACE(clip.name);
    phonoscope::audio::Audio a = gridAudio(clip.name);
    recognition::Alignment al = aligner().align(a.samples, a.rate_hz, clip.sentence);
    expectWellFormed(al, recognition::transcriptWords(clip.sentence));
    expectCoversSpeech(al, a);
    EXPECT_TRUE(al.guessed_words.empty());
  }
}

TEST(Align, BilabialClosuresAreQuieterThanTheVowelsAfterThem) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  if (!fs::is_directory(PHONOSCOPE_SHARED_DIR "/corpora/grid")) GTEST_SKIP() << "GRID clips absent";
  int closures = 0;
  for (const GridClip& clip : kGrid) {
    phonoscope::audio::Audio a = gridAudio(clip.name);
    recognition::Alignment al = aligner().align(a.samples, a.rate_hz, clip.sentence);
    for (std::size_t i = 0; i + 1 < al.phones.size(); ++i) {
      const sm::PhoneInterval& p = al.phones[i];
      if (p.phone != "B" && p.phone != "P" && p.phone != "M") continue;
      // The closure's first half against the next vowel (skipping an /l/ of "bl", "pl").
      std::size_t v = i + 1;
      while (v < al.phones.size() && std::string("AEIOU").find(al.phones[v].phone[0]) == std::string::npos) ++v;
      if (v == al.phones.size()) continue;
      const double closure = rms(a, p.start_s, (p.start_s + p.end_s) / 2);
      const double vowel = rms(a, al.phones[v].start_s, al.phones[v].end_s);
      const std::string what = std::string(clip.name) + " " + p.word + " /" + p.phone + "/";
      EXPECT_LT(closure, 0.5 * vowel) << what << " at " << p.start_s << " s";
      EXPECT_LT(al.phones[v].start_s - p.end_s, 0.2) << what << ": the vowel follows the release";
      ++closures;
    }
  }
  EXPECT_GE(closures, 6);
}

TEST(Align, TestdataRecordings) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  const fs::path data = "/usr/share/pocketsphinx/test/data";
  if (!fs::is_directory(data / "librivox")) GTEST_SKIP() << "pocketsphinx-testdata not installed";
  phonoscope::audio::ReadOptions raw;
  raw.raw_rate_hz = 16000;
  phonoscope::audio::Audio go = phonoscope::audio::readAudio((data / "goforward.raw").string(), raw);
  recognition::Alignment al = aligner().align(go.samples, go.rate_hz, "go forward ten meters");
  expectWellFormed(al, {"go", "forward", "ten", "meters"});
  expectCoversSpeech(al, go);

  const std::string clip = "sense_and_sensibility_01_austen_64kb-0880";
  phonoscope::audio::Audio a = phonoscope::audio::readAudio((data / "librivox" / (clip + ".wav")).string());
  const std::string sentence = "he was not an ill disposed young man";
  al = aligner().align(a.samples, a.rate_hz, sentence);
  expectWellFormed(al, recognition::transcriptWords(sentence));
  expectCoversSpeech(al, a);
}

// pocketsphinx-testdata's "go forward ten meters": headerless 16-bit PCM at 16 kHz.
const fs::path kGoForward = "/usr/share/pocketsphinx/test/data/goforward.raw";

phonoscope::audio::Audio goForward() {
  phonoscope::audio::ReadOptions options;
  options.raw_rate_hz = 16000;
  return phonoscope::audio::readAudio(kGoForward.string(), options);
}

TEST(Align, WordsMissingFromTheDictionaryAreGuessedAndNamed) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  if (!fs::exists(kGoForward)) GTEST_SKIP() << "pocketsphinx-testdata not installed";
  phonoscope::audio::Audio go = goForward();
  recognition::Alignment known = aligner().align(go.samples, go.rate_hz, "go forward ten meters");
  recognition::Alignment al = aligner().align(go.samples, go.rate_hz, "go forwerd ten meeterz");
  EXPECT_EQ(al.guessed_words, (std::vector<std::string>{"forwerd", "meeterz"}));
  ASSERT_EQ(al.words.size(), 4u);
  EXPECT_TRUE(al.words[1].guessed);
  EXPECT_FALSE(al.words[0].guessed);
  for (std::size_t i = 0; i < 4; ++i) {  // the guesses land where the real words are
    EXPECT_NEAR(al.words[i].start_s, known.words[i].start_s, 0.05) << al.words[i].word;
    EXPECT_NEAR(al.words[i].end_s, known.words[i].end_s, 0.05) << al.words[i].word;
  }
}

TEST(Align, TranscriptNotSpokenFailsCleanly) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  if (!fs::exists(kGoForward)) GTEST_SKIP() << "pocketsphinx-testdata not installed";
  phonoscope::audio::Audio go = goForward();
  for (const char* text : {"go forward ten meters ball four", "blue", "she sells sea shells on the shore"}) {
    try {
      recognition::Alignment al = aligner().align(go.samples, go.rate_hz, text);
      EXPECT_EQ(al.words.size(), recognition::transcriptWords(text).size()) << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("could not be aligned"), std::string::npos) << e.what();
    }
  }
}

TEST(Align, BadInputIsRefused) {
  if (!modelInstalled()) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  std::vector<float> silence(16000, 0.0f);
  EXPECT_THROW(aligner().align(silence, 44100, "hello"), std::invalid_argument);
  EXPECT_THROW(aligner().align(silence, 16000, " ,. "), std::invalid_argument);
  recognition::AlignOptions missing;
  missing.model_dir = "/nonexistent/model";
  try {
    recognition::Aligner bad(missing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/model: PocketSphinx acoustic model not found (install pocketsphinx-en-us)");
  }
}
