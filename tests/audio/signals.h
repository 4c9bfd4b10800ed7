// Test signals with known content, and files made from them with libsndfile.
#pragma once

#include <sndfile.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "audio/audio.h"

namespace phonoscope::audio::test {

constexpr double kPi = 3.14159265358979323846;

inline std::vector<float> sine(double hz, double rate_hz, double seconds, double amplitude) {
  std::vector<float> out(static_cast<size_t>(std::lround(seconds * rate_hz)));
  for (size_t n = 0; n < out.size(); ++n)
    out[n] = static_cast<float>(amplitude * std::sin(2 * kPi * hz * n / rate_hz));
  return out;
}

// Amplitude of the component at `hz`, from the middle of the signal (Hann-weighted DFT bin,
// edges skipped so filter start-up does not count).
inline double amplitudeAt(const Audio& a, double hz) {
  size_t skip = a.samples.size() / 8, n = a.samples.size() - 2 * skip;
  std::complex<double> sum = 0;
  double weight = 0;
  for (size_t i = 0; i < n; ++i) {
    double w = 0.5 - 0.5 * std::cos(2 * kPi * (i + 0.5) / n);
    sum += w * double(a.samples[skip + i]) * std::polar(1.0, -2 * kPi * hz * i / a.rate_hz);
    weight += w;
  }
  return 2 * std::abs(sum) / weight;
}

// Root mean square of the middle of the signal.
inline double rms(const Audio& a) {
  size_t skip = a.samples.size() / 8;
  double sum = 0;
  for (size_t i = skip; i < a.samples.size() - skip; ++i) sum += a.samples[i] * a.samples[i];
  return std::sqrt(sum / (a.samples.size() - 2 * skip));
}

// Writes interleaved samples with libsndfile in `format` (SF_FORMAT_WAV | SF_FORMAT_PCM_16...).
inline void writeSound(const std::string& path, const std::vector<float>& interleaved, int channels,
                       int rate_hz, int format) {
  SF_INFO info{};
  info.samplerate = rate_hz;
  info.channels = channels;
  info.format = format;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!file) throw std::runtime_error(path + ": " + sf_strerror(nullptr));
  sf_writef_float(file, interleaved.data(), interleaved.size() / channels);
  sf_close(file);
}

// A fresh folder under the system temp folder, removed with the object.
struct TempFolder {
  std::filesystem::path path;
  explicit TempFolder(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("phonoscope_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::string operator/(const std::string& file) const { return (path / file).string(); }
};

}  // namespace phonoscope::audio::test
