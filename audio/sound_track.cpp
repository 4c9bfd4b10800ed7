// The sound track of any file: libsndfile first, then the ffmpeg program for containers it
// does not read (video files), decoded to 16-bit mono PCM through a pipe.
#include "audio/audio.h"

#include "common/subprocess.h"

#include <cstdint>
#include <memory>
#include <stdexcept>

namespace phonoscope::audio {
namespace {

constexpr int kDecodeRateHz = 16000;

// Runs ffmpeg with its standard output on a pipe; returns the decoded samples.
// `unknown` is libsndfile's complaint, kept when ffmpeg cannot read the file either.
std::vector<float> decodeWithFfmpeg(const std::string& path, const std::string& unknown) {
  common::ChildOptions options;
  options.pipe_output = true;
  std::unique_ptr<common::ChildProcess> ffmpeg;
  try {
    ffmpeg = std::make_unique<common::ChildProcess>(
        std::vector<std::string>{"ffmpeg", "-nostdin", "-v", "error", "-i", path, "-vn", "-ac", "1", "-ar",
                                 std::to_string(kDecodeRateHz), "-f", "s16le", "-"},
        options);
  } catch (const std::runtime_error&) {
    throw std::runtime_error(unknown + "; the ffmpeg program (Debian package ffmpeg) is missing");
  }
  std::vector<float> samples;
  std::int16_t buffer[4096];
  std::size_t pending = 0;  // bytes of a sample split across reads
  unsigned char* bytes = reinterpret_cast<unsigned char*>(buffer);
  for (std::size_t n; (n = ffmpeg->read(bytes + pending, sizeof buffer - pending)) > 0;) {
    pending += n;
    const std::size_t whole = pending / 2;
    for (std::size_t i = 0; i < whole; ++i) samples.push_back(buffer[i] / 32768.0f);
    requireSampleLimit(double(samples.size()), kDecodeRateHz, path);
    if (pending % 2) bytes[0] = bytes[whole * 2];
    pending %= 2;
  }
  if (ffmpeg->wait() != 0 || samples.empty())
    throw std::runtime_error(unknown + "; ffmpeg finds no sound track in it either");
  return samples;
}

}  // namespace

Audio readSoundTrack(const std::string& path) {
  try {
    return readAudio(path);
  } catch (const UnknownFormatError& unknown) {
    Audio audio;
    audio.rate_hz = kDecodeRateHz;
    audio.samples = decodeWithFfmpeg(path, unknown.what());
    return audio;
  }
}

}  // namespace phonoscope::audio
