// The analyse subcommand end to end: outputs, formats, exit statuses, bad input.
#include "audio/audio.h"
#include "common/frames.h"
#include "signals.h"
#include "synth_speech.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

namespace phonoscope::audio {
namespace {

using test::TempFolder;

struct Result {
  int status;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Result phonoscope(const TempFolder& temp, const std::string& args) {
  std::string command = std::string(PHONOSCOPE_CLI) + " " + args + " >" + (temp / "stdout") +
                        " 2>" + (temp / "stderr");
  int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(temp / "stdout"),
          slurp(temp / "stderr")};
}

class AnalyseCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    speech_ = new test::Speech(test::synthesise("Open the window. Let the fresh air in."));
  }
  static void TearDownTestSuite() { delete speech_; }
  std::string speechWav() {
    std::string path = temp_ / "speech.wav";
    test::writeWav(path, *speech_);
    return path;
  }
  static test::Speech* speech_;
  TempFolder temp_{"cli"};
};
test::Speech* AnalyseCommand::speech_ = nullptr;

TEST_F(AnalyseCommand, WritesJsonAndTheExposureSheet) {
  std::string wav = speechWav();
  Result r = phonoscope(temp_, "analyse " + wav + " --fps 24 -o " + (temp_ / "a.json") +
                                   " --sheet " + (temp_ / "sheet.tsv"));
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(temp_ / "a.json"));
  Analysis expected = analyse(readAudio(wav), 24);
  EXPECT_EQ(j["fps"], 24.0);
  ASSERT_EQ(j["accents"].size(), expected.accents.size());
  EXPECT_GE(j["accents"].size(), 8u);  // "o-pen the win-dow let the fresh air in"
  EXPECT_EQ(j["pauses"].size(), expected.pauses.size());
  std::istringstream sheet(slurp(temp_ / "sheet.tsv"));
  int lines = 0;
  for (std::string line; std::getline(sheet, line);) ++lines;
  EXPECT_EQ(lines, 1 + phonoscope::common::frameCount(expected.duration_s, 24));
}

TEST_F(AnalyseCommand, TsvToStandardOutputAndRawInput) {
  std::string wav = speechWav();
  Result tsv = phonoscope(temp_, "analyse " + wav + " --format tsv");
  ASSERT_EQ(tsv.status, 0) << tsv.err;
  EXPECT_EQ(tsv.out.rfind("time_s\tframe\tstrength\tonset_s\n", 0), 0u);

  // The same samples as headerless 16-bit PCM give the same accents.
  Audio a = readAudio(wav);
  std::ofstream raw(temp_ / "speech.raw", std::ios::binary);
  for (float x : a.samples) {
    int16_t s = static_cast<int16_t>(std::lround(x * 32768.0f));
    raw.put(char(s & 0xff)).put(char((s >> 8) & 0xff));
  }
  raw.close();
  Result from_raw = phonoscope(temp_, "analyse " + (temp_ / "speech.raw") + " --raw-rate " +
                                          std::to_string(a.rate_hz) + " --format tsv");
  ASSERT_EQ(from_raw.status, 0) << from_raw.err;
  EXPECT_EQ(from_raw.out, tsv.out);
}

TEST_F(AnalyseCommand, KeepsExistingOutputsUnlessForced) {
  std::string wav = speechWav(), out = temp_ / "a.json";
  std::ofstream(out) << "keep me";
  Result refused = phonoscope(temp_, "analyse " + wav + " -o " + out);
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find(out), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(out), "keep me");
  EXPECT_EQ(phonoscope(temp_, "analyse " + wav + " -o " + out + " --force").status, 0);
  EXPECT_NO_THROW(nlohmann::json::parse(slurp(out)));
}

TEST_F(AnalyseCommand, BadInputFailsWithOneLineAndNoOutput) {
  std::ofstream(temp_ / "notes.wav") << "not audio at all";
  for (const std::string& input : {temp_ / "missing.wav", temp_ / "notes.wav"}) {
    Result r = phonoscope(temp_, "analyse " + input + " -o " + (temp_ / "out.json"));
    EXPECT_EQ(r.status, 1) << input;
    EXPECT_NE(r.err.find(input + ": "), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(temp_ / "out.json"));
  }
}

TEST_F(AnalyseCommand, BadUsageExits2) {
  std::string wav = speechWav();
  for (std::string args :
       {std::string("analyse"), "analyse " + wav + " --fps 0", "analyse " + wav + " --fps -3",
        "analyse " + wav + " --raw-rate 0", "analyse " + wav + " --format xml"})
    EXPECT_EQ(phonoscope(temp_, args).status, 2) << args;
}

TEST_F(AnalyseCommand, SilenceIsOnePauseNotAnError) {
  std::string wav = temp_ / "silence.wav";
  test::writeSound(wav, std::vector<float>(32000, 0.0f), 1, 16000,
                   SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  Result r = phonoscope(temp_, "analyse " + wav);
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["accents"].empty());
  ASSERT_EQ(j["pauses"].size(), 1u);
  EXPECT_EQ(j["pauses"][0]["start_s"], 0.0);
  EXPECT_EQ(j["pauses"][0]["end_s"], 2.0);
}

}  // namespace
}  // namespace phonoscope::audio
