// Reading sound files with libsndfile, downmixed to mono, with one-line errors for bad input.
#include "audio/audio.h"

#include <sndfile.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <regex>
#include <stdexcept>

namespace phonoscope::audio {
namespace {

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
  static const std::regex chunk(R"((data|SSND) : (\d+) \(should be (\d+)\))");
  std::string text = log;
  for (std::sregex_iterator it(text.begin(), text.end(), chunk), end; it != end; ++it) {
    unsigned long long claimed = std::stoull((*it)[2]), actual = std::stoull((*it)[3]);
    if (claimed != 0 && claimed != 0xFFFFFFFFull && actual < claimed) return true;
  }
  return false;
}

SndfilePtr open(const std::string& path, const ReadOptions& options, SF_INFO& info) {
  info = {};
  if (options.raw_rate_hz != 0) {
    if (!(options.raw_rate_hz >= 1 && options.raw_rate_hz <= 1e6))
      fail(path, "raw sample rate must be between 1 and 1000000 Hz");
    if (options.raw_channels < 1 || options.raw_channels > 64)
      fail(path, "raw channel count must be between 1 and 64");
    info.samplerate = static_cast<int>(std::lround(options.raw_rate_hz));
    info.channels = options.raw_channels;
    info.format = SF_FORMAT_RAW | SF_FORMAT_PCM_16 | SF_ENDIAN_LITTLE;
  }
  SndfilePtr file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) fail(path, std::string("not a readable audio file (") + sf_strerror(nullptr) + ")");
  return file;
}

}  // namespace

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
  if (fs::file_size(path, error) == 0) fail(path, "empty file");

  SF_INFO info;
  SndfilePtr file = open(path, options, info);
  if (info.samplerate <= 0) fail(path, "sample rate is " + std::to_string(info.samplerate));
  if (info.channels <= 0) fail(path, "channel count is " + std::to_string(info.channels));
  if (headerPromisesMore(file.get())) fail(path, "truncated (the header promises more audio)");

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
    block.resize(block_frames * info.channels);
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR)
    fail(path, std::string("decoding failed (") + sf_strerror(file.get()) + ")");
  if (info.seekable && info.frames > 0 && frames_read < info.frames)
    fail(path, "truncated (" + std::to_string(frames_read) + " of " +
                   std::to_string(info.frames) + " frames)");
  if (audio.samples.empty()) fail(path, "no audio samples");
  return audio;
}

}  // namespace phonoscope::audio
