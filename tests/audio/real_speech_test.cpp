// Accents on real speech: Debian's pocketsphinx-testdata recordings and the GRID clips,
// against the syllable counts of their transcripts. Skipped when the data is absent.
#include "audio/audio.h"
#include "signals.h"
#include "synth_speech.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace phonoscope::audio {
namespace {

const fs::path kPocketsphinx = "/usr/share/pocketsphinx/test/data";

struct Recording {
  std::string path, transcript;
  double raw_rate_hz = 0;
};

// "<s> words </s> (id)" lines of a pocketsphinx transcription file.
std::vector<Recording> transcribed(const fs::path& folder, const std::string& transcription) {
  std::vector<Recording> out;
  std::ifstream in(folder / transcription);
  static const std::regex line(R"(<s>\s*(.*?)\s*</s>\s*\((\S+)\))");
  std::string text;
  std::smatch m;
  while (std::getline(in, text))
    if (std::regex_search(text, m, line))
      out.push_back({(folder / (m[2].str() + ".wav")).string(), m[1]});
  return out;
}

void expectAccentsMatchSyllables(const Recording& r) {
  SCOPED_TRACE(r.path);
  ReadOptions options;
  options.raw_rate_hz = r.raw_rate_hz;
  Analysis a = analyse(readAudio(r.path, options), 25);
  int syllables = test::syllableCount(r.transcript);
  std::printf("%-60s %3d syllables %3d accents (%+.0f %%)\n", fs::path(r.path).filename().c_str(),
              syllables, static_cast<int>(a.accents.size()),
              100.0 * (static_cast<int>(a.accents.size()) - syllables) / syllables);
  EXPECT_NEAR(a.accents.size(), syllables, 0.25 * syllables) << r.transcript;
  for (const Accent& accent : a.accents)
    for (const Interval& p : a.pauses)
      EXPECT_FALSE(accent.time_s >= p.start_s && accent.time_s <= p.end_s)
          << "accent at " << accent.time_s << " s inside pause " << p.start_s << "-" << p.end_s;
}

TEST(AccentsOnRealSpeech, PocketsphinxRecordingsHaveAboutOneAccentPerSyllable) {
  if (!fs::exists(kPocketsphinx))
    GTEST_SKIP() << kPocketsphinx << " absent (pocketsphinx-testdata)";
  std::vector<Recording> all = transcribed(kPocketsphinx / "cards", "cards.transcription");
  for (Recording& r : transcribed(kPocketsphinx / "librivox", "transcription")) all.push_back(r);
  // goforward.raw: headerless 16 kHz, the utterance of goforward.gram's first rule.
  all.push_back({(kPocketsphinx / "goforward.raw").string(), "go forward ten meters", 16000});
  ASSERT_GE(all.size(), 11u);
  for (const Recording& r : all) expectAccentsMatchSyllables(r);
}

TEST(AccentsOnRealSpeech, GridClipsHaveAboutOneAccentPerSyllable) {
  const fs::path grid = fs::path(PHONOSCOPE_SHARED_DIR) / "corpora" / "grid";
  if (!fs::exists(grid)) GTEST_SKIP() << grid << " absent";
  const std::vector<std::pair<std::string, std::string>> clips = {
      {"bbaf2n", "bin blue at f two now"},
      {"lbax4n", "lay blue at x four now"},
      {"pwij3p", "place white in j three please"},
      {"sbwe5n", "set blue with e five now"},
      {"swiz3n", "set white in z three now"}};
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg absent";
  test::TempFolder temp("grid");
  for (const auto& [code, sentence] : clips) {
    std::string wav = temp / (code + ".wav");
    std::string command = "ffmpeg -nostdin -loglevel error -y -i '" +
                          (grid / (code + ".mpg")).string() + "' -vn -c:a pcm_s16le '" + wav + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    expectAccentsMatchSyllables({wav, sentence});
  }
}

}  // namespace
}  // namespace phonoscope::audio
