// Reading sound files with libsndfile, downmixed to mono, with one-line errors for bad input.
#include "audio/audio.h"

#include <sndfile.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace phonoscope::audio {
namespace {

// Rates outside this range are not speech recordings (and would resample to absurd sizes).
constexpr int kMinRateHz = 1000, kMaxRateHz = 1000000;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error(path + ": " + problem);
}

struct SndfileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

// libsndfile clamps a WAV 'data' or AIFF 'SSND' chunk that claims more bytes than the file
// holds and notes "data : claimed (should be actual)" in its log. Sizes 0 and 0xFFFFFFFF
// are the streaming writers' "length unknown" placeholders, not truncation.
bool headerPromisesMore(SNDFILE* file) {
  char log[8192] = {};
  sf_command(file, SFC_GET_LOG_INFO, log, sizeof log);
  const std::string text = log;
  for (const char* chunk : {"data : ", "SSND : "})
    for (size_t at = text.find(chunk); at != std::string::npos; at = text.find(chunk, at + 1)) {
      char* rest = nullptr;
      unsigned long long claimed = std::strtoull(text.c_str() + at + 7, &rest, 10);
      unsigned long long actual = 0;
      if (std::sscanf(rest, " (should be %llu)", &actual) != 1) continue;
      if (claimed != 0 && claimed != 0xFFFFFFFFull && actual < claimed) return true;
    }
  return false;
}

// libsndfile refuses a WAV whose format chunk has a zero rate or channel count with an
// obscure message; this finds those two fields in the RIFF header to say so plainly.
std::string wavFormatProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char riff[12];
  if (!in.read(riff, 12) || std::memcmp(riff, "RIFF", 4) || std::memcmp(riff + 8, "WAVE", 4))
    return "";
  char header[8];
  while (in.read(header, 8)) {
    uint32_t size = uint8_t(header[4]) | uint8_t(header[5]) << 8 | uint8_t(header[6]) << 16 |
                    uint32_t(uint8_t(header[7])) << 24;
    if (std::memcmp(header, "fmt ", 4) == 0) {
      unsigned char fmt[8];
      if (!in.read(reinterpret_cast<char*>(fmt), 8)) return "";
      uint32_t channels = fmt[2] | fmt[3] << 8;
      uint32_t rate = fmt[4] | fmt[5] << 8 | fmt[6] << 16 | uint32_t(fmt[7]) << 24;
      if (rate == 0) return "sample rate is 0";
      if (channels == 0) return "channel count is 0";
      return "";
    }
    in.seekg(size + (size & 1), std::ios::cur);
  }
  return "";
}

SndfilePtr open(const std::string& path, const ReadOptions& options, SF_INFO& info) {
  info = {};
  if (options.raw_rate_hz != 0) {
    if (!(options.raw_rate_hz >= kMinRateHz && options.raw_rate_hz <= kMaxRateHz))
      fail(path, "raw sample rate must be between 1000 and 1000000 Hz");
    if (options.raw_channels < 1 || options.raw_channels > 64)
      fail(path, "raw channel count must be between 1 and 64");
    info.samplerate = static_cast<int>(std::lround(options.raw_rate_hz));
    info.channels = options.raw_channels;
    info.format = SF_FORMAT_RAW | SF_FORMAT_PCM_16 | SF_ENDIAN_LITTLE;
  }
  SndfilePtr file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) {
    std::string problem = options.raw_rate_hz != 0 ? "" : wavFormatProblem(path);
    if (!problem.empty()) fail(path, problem);
    throw UnknownFormatError(path + ": not a readable audio file (" + sf_strerror(nullptr) + ")");
  }
  return file;
}

}  // namespace

void requireSampleLimit(double samples, double rate_hz, const std::string& path) {
  if (samples <= double(kMaxSamples)) return;
  char text[160];
  std::snprintf(text, sizeof text, ": longer than %lld samples (%.0f s at %.0f Hz), the limit of a sound track",
                kMaxSamples, kMaxSamples / rate_hz, rate_hz);
  throw std::runtime_error(path + text);
}

std::vector<float> downmix(const std::vector<float>& interleaved, int channels) {
  if (channels <= 1) return interleaved;
  std::vector<float> mono(interleaved.size() / channels);
  for (size_t i = 0; i < mono.size(); ++i) {
    double sum = 0;
    for (int c = 0; c < channels; ++c) sum += interleaved[i * channels + c];
    mono[i] = static_cast<float>(sum / channels);
  }
  return mono;
}

Audio readAudio(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(path, error)) fail(path, "file not found");
  if (!fs::is_regular_file(path, error)) fail(path, "not a regular file");
  if (!std::ifstream(path)) fail(path, "cannot be read");
  if (fs::file_size(path, error) == 0) fail(path, "empty file");

  SF_INFO info;
  SndfilePtr file = open(path, options, info);
  if (info.samplerate <= 0) fail(path, "sample rate is " + std::to_string(info.samplerate));
  if (info.samplerate < kMinRateHz || info.samplerate > kMaxRateHz)
    fail(path,
         "sample rate " + std::to_string(info.samplerate) + " Hz is outside 1000..1000000 Hz");
  if (info.channels <= 0) fail(path, "channel count is " + std::to_string(info.channels));
  if (headerPromisesMore(file.get())) fail(path, "truncated (the header promises more audio)");
  if (info.seekable) requireSampleLimit(double(info.frames), info.samplerate, path);

  Audio audio;
  audio.rate_hz = info.samplerate;
  constexpr sf_count_t block_frames = 4096;
  std::vector<float> block(block_frames * info.channels);
  sf_count_t frames_read = 0;
  for (;;) {
    sf_count_t n = sf_readf_float(file.get(), block.data(), block_frames);
    if (n <= 0) break;
    frames_read += n;
    block.resize(n * info.channels);
    std::vector<float> mono = downmix(block, info.channels);
    for (float x : mono)
      if (!std::isfinite(x)) fail(path, "non-finite sample values");
    audio.samples.insert(audio.samples.end(), mono.begin(), mono.end());
    requireSampleLimit(double(audio.samples.size()), info.samplerate, path);
    block.resize(block_frames * info.channels);
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR)
    fail(path, std::string("decoding failed (") + sf_strerror(file.get()) + ")");
  if (info.seekable && info.frames > 0 && frames_read < info.frames)
    fail(path, "truncated (" + std::to_string(frames_read) + " of " + std::to_string(info.frames) +
                   " frames)");
  if (audio.samples.empty()) fail(path, "no audio samples");
  return audio;
}

}  // namespace phonoscope::audio
