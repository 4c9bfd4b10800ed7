// Randomised corruption of valid sound files (a fuzz test of the reader): every corrupted
// file either reads as sane audio that analyses without error, or is refused with a
// one-line error naming the file. Seeded, so a failure replays.
#include "audio/audio.h"
#include "signals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>

namespace phonoscope::audio {
namespace {

using namespace test;

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// One random damage: truncation, flipped bits, a garbled header, inserted or deleted bytes.
std::string corrupt(std::string bytes, std::mt19937& random) {
  auto below = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(random); };
  switch (below(5)) {
    case 0:
      bytes.resize(below(bytes.size()));
      break;
    case 1:
      for (int i = 0, n = 1 + below(20); i < n; ++i)
        bytes[below(bytes.size())] ^= char(1 << below(8));
      break;
    case 2:
      for (int i = 0, n = 1 + below(8); i < n; ++i)
        bytes[below(std::min<size_t>(64, bytes.size()))] = char(below(256));
      break;
    case 3:
      bytes.insert(below(bytes.size()), std::string(1 + below(64), char(below(256))));
      break;
    default:
      bytes.erase(below(bytes.size()), 1 + below(64));
  }
  return bytes;
}

// True when the file read (and then analysed sanely), false when it was refused cleanly.
bool readsSanelyOrRefuses(const std::string& path, const ReadOptions& options = {}) {
  Audio audio;
  try {
    audio = readAudio(path, options);
  } catch (const std::runtime_error& e) {
    std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return false;
  }
  EXPECT_FALSE(audio.samples.empty());
  EXPECT_GE(audio.rate_hz, 1000);
  EXPECT_TRUE(std::all_of(audio.samples.begin(), audio.samples.end(),
                          [](float x) { return std::isfinite(x); }));
  Analysis a = analyse(audio, 25);
  for (const Accent& accent : a.accents) {
    EXPECT_GE(accent.time_s, 0);
    EXPECT_LE(accent.time_s, a.duration_s);
  }
  return true;
}

TEST(CorruptAudioFiles, ReadSanelyOrFailCleanly) {
  TempFolder temp("corrupt");
  std::vector<float> bursts = sine(220, 16000, 0.6, 0.5);
  for (size_t i = 0; i < bursts.size(); ++i)
    if ((i / 1600) % 2) bursts[i] *= 0.01f;  // 100 ms loud, 100 ms quiet
  std::vector<std::string> seeds;
  for (auto [name, format] : {std::pair{"a.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16},
                              {"b.wav", SF_FORMAT_WAV | SF_FORMAT_FLOAT},
                              {"c.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16},
                              {"d.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS},
                              {"e.aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_16}}) {
    writeSound(temp / name, bursts, 1, 16000, format);
    seeds.push_back(temp / name);
  }
  std::mt19937 random(20240601);
  int refused = 0, read = 0;
  for (int round = 0; round < 80; ++round)
    for (const std::string& seed : seeds) {
      std::string path = temp / ("damaged_" + std::to_string(round) + "_" +
                                 std::filesystem::path(seed).filename().string());
      std::ofstream(path, std::ios::binary) << corrupt(bytesOf(seed), random);
      SCOPED_TRACE(path);
      (readsSanelyOrRefuses(path) ? read : refused) += 1;
      std::filesystem::remove(path);
    }
  std::printf("%d corrupted files read, %d refused\n", read, refused);
  EXPECT_GT(refused, 0);
  EXPECT_GT(read, 0);
}

TEST(CorruptAudioFiles, RandomBytesAsAudioOrRawPcm) {
  TempFolder temp("random_bytes");
  std::mt19937 random(99);
  ReadOptions raw;
  raw.raw_rate_hz = 16000;
  for (int i = 0; i < 100; ++i) {
    std::string bytes(std::uniform_int_distribution<size_t>(1, 4000)(random), '\0');
    for (char& b : bytes) b = char(random());
    if (i % 4 == 0) bytes.replace(0, std::min<size_t>(4, bytes.size()), "RIFF");
    std::string path = temp / ("random" + std::to_string(i) + ".wav");
    std::ofstream(path, std::ios::binary) << bytes;
    SCOPED_TRACE(path);
    readsSanelyOrRefuses(path);
    readsSanelyOrRefuses(path, raw);
  }
}

}  // namespace
}  // namespace phonoscope::audio
