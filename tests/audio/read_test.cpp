// Reading sound files: formats, rates, channel counts, raw PCM, and bad input.
#include "audio/audio.h"
#include "signals.h"

#include <gtest/gtest.h>

#include <fstream>

namespace phonoscope::audio {
namespace {

using namespace test;

// Stereo 44.1 kHz: 440 Hz on the left, 1 kHz on the right, both at 0.5.
std::vector<float> stereoTones(double rate_hz, double seconds) {
  std::vector<float> left = sine(440, rate_hz, seconds, 0.5),
                     right = sine(1000, rate_hz, seconds, 0.5);
  std::vector<float> out;
  for (size_t i = 0; i < left.size(); ++i) out.insert(out.end(), {left[i], right[i]});
  return out;
}

struct Format {
  const char* extension;
  int format;
  double tolerance;  // amplitude tolerance (lossy codecs get more)
};

TEST(ReadAudio, ReadsEveryFormatDownmixedToMono) {
  TempFolder temp("read_formats");
  for (Format f : {Format{"wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 0.005},
                   Format{"flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 0.005},
                   Format{"aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_24, 0.005},
                   Format{"ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 0.03}}) {
    SCOPED_TRACE(f.extension);
    std::string path = temp / (std::string("tones.") + f.extension);
    writeSound(path, stereoTones(44100, 1.0), 2, 44100, f.format);
    Audio a = readAudio(path);
    EXPECT_EQ(a.rate_hz, 44100);
    EXPECT_NEAR(a.duration_s(), 1.0, 0.001);
    // The mono mix is the channel average: each tone at half its amplitude.
    EXPECT_NEAR(amplitudeAt(a, 440), 0.25, f.tolerance);
    EXPECT_NEAR(amplitudeAt(a, 1000), 0.25, f.tolerance);
    EXPECT_NEAR(rms(a), 0.25, f.tolerance);  // two tones of 0.25: sqrt(2 * 0.25^2 / 2)
  }
}

TEST(ReadAudio, AnyRateAndChannelCount) {
  TempFolder temp("read_channels");
  const int channels = 5;
  std::vector<float> mono = sine(300, 22050, 0.5, 0.8), interleaved;
  for (float x : mono)
    for (int c = 0; c < channels; ++c) interleaved.push_back(c == 0 ? x : 0.0f);
  std::string path = temp / "five.wav";
  writeSound(path, interleaved, channels, 22050, SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  Audio a = readAudio(path);
  EXPECT_EQ(a.rate_hz, 22050);
  ASSERT_EQ(a.samples.size(), mono.size());
  for (size_t i = 0; i < mono.size(); i += 97) EXPECT_NEAR(a.samples[i], mono[i] / channels, 1e-6);
}

TEST(ReadAudio, HeaderlessPcmAtTheStatedRate) {
  TempFolder temp("read_raw");
  std::vector<int16_t> pcm = {0, 1000, -1000, 32767, -32768, 12345};
  std::string path = temp / "speech.raw";
  {
    std::ofstream f(path, std::ios::binary);
    for (int16_t s : pcm) f.put(char(s & 0xff)).put(char((s >> 8) & 0xff));  // little-endian
  }
  ReadOptions options;
  options.raw_rate_hz = 8000;
  Audio a = readAudio(path, options);
  EXPECT_EQ(a.rate_hz, 8000);
  ASSERT_EQ(a.samples.size(), pcm.size());
  for (size_t i = 0; i < pcm.size(); ++i) EXPECT_FLOAT_EQ(a.samples[i], pcm[i] / 32768.0f);

  options.raw_channels = 2;  // the same bytes as stereo pairs, averaged
  Audio stereo = readAudio(path, options);
  ASSERT_EQ(stereo.samples.size(), pcm.size() / 2);
  for (size_t i = 0; i < stereo.samples.size(); ++i)
    EXPECT_FLOAT_EQ(stereo.samples[i], (pcm[2 * i] + pcm[2 * i + 1]) / 2.0f / 32768.0f);
}

TEST(Downmix, AveragesChannels) {
  std::vector<float> stereo = {1, 0, 0.5f, -0.5f, -1, 1};
  EXPECT_EQ(downmix(stereo, 2), (std::vector<float>{0.5f, 0, 0}));
  EXPECT_EQ(downmix(stereo, 1), stereo);
}

// The error for reading `path` (empty when it reads).
std::string readError(const std::string& path, const ReadOptions& options = {}) {
  try {
    readAudio(path, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& path, const std::string& problem,
                   const ReadOptions& options = {}) {
  std::string error = readError(path, options);
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << "error should start with the path: " << error;
  EXPECT_NE(error.find(problem), std::string::npos) << error;
}

TEST(ReadAudio, RefusesBadInputWithTheFileAndTheProblem) {
  TempFolder temp("read_bad");
  expectRefused(temp / "missing.wav", "not found");
  expectRefused(temp.path.string(), "not a regular file");

  std::ofstream(temp / "empty.wav").close();
  expectRefused(temp / "empty.wav", "empty file");

  std::ofstream(temp / "text.wav") << "This is not a sound file, only some words.\n";
  expectRefused(temp / "text.wav", "not a readable audio file");

  writeSound(temp / "no_samples.wav", {}, 1, 16000, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  expectRefused(temp / "no_samples.wav", "no audio samples");

  writeSound(temp / "whole.wav", sine(440, 16000, 1.0, 0.5), 1, 16000,
             SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  std::string bytes;
  {
    std::ifstream in(temp / "whole.wav", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(temp / "truncated.wav", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expectRefused(temp / "truncated.wav", "truncated");

  std::string zero_rate = bytes;
  zero_rate.replace(24, 8, std::string(8, '\0'));  // fmt chunk: sample rate, byte rate
  std::ofstream(temp / "zero_rate.wav", std::ios::binary) << zero_rate;
  expectRefused(temp / "zero_rate.wav", "sample rate is 0");

  std::vector<float> nan = sine(440, 16000, 0.1, 0.5);
  nan[100] = std::nanf("");
  writeSound(temp / "nan.wav", nan, 1, 16000, SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  expectRefused(temp / "nan.wav", "non-finite");

  ReadOptions raw;
  raw.raw_rate_hz = -5;
  expectRefused(temp / "whole.wav", "raw sample rate", raw);
}

TEST(ReadAudio, PureSilenceIsOnePauseAndNoAccents) {
  TempFolder temp("read_silence");
  writeSound(temp / "silence.wav", std::vector<float>(3 * 16000, 0.0f), 1, 16000,
             SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  Analysis a = analyse(readAudio(temp / "silence.wav"), 25);
  EXPECT_TRUE(a.accents.empty());
  EXPECT_TRUE(a.voiced.empty());
  ASSERT_EQ(a.pauses.size(), 1u);
  EXPECT_EQ(a.pauses[0].start_s, 0.0);
  EXPECT_EQ(a.pauses[0].end_s, 3.0);
  ASSERT_EQ(a.opening.size(), 75u);
  for (double v : a.opening) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace phonoscope::audio
