// Band-limited resampling with libsoxr (linear-phase, high-quality recipe, one thread).
#include "audio/audio.h"

#include <soxr.h>

#include <cmath>
#include <stdexcept>

namespace phonoscope::audio {

Audio resample(const Audio& audio, double rate_hz) {
  if (!(audio.rate_hz > 0) || !(rate_hz > 0) || !std::isfinite(rate_hz))
    throw std::invalid_argument("resample: sample rates must be positive");
  if (audio.rate_hz == rate_hz || audio.samples.empty()) return {audio.samples, rate_hz};

  Audio out;
  out.rate_hz = rate_hz;
  out.samples.resize(
      static_cast<size_t>(std::llround(audio.samples.size() * rate_hz / audio.rate_hz)));
  if (out.samples.empty()) return out;  // too short to give a sample (soxr takes no empty output)
  soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
  soxr_quality_spec_t quality = soxr_quality_spec(SOXR_HQ, 0);
  soxr_runtime_spec_t runtime = soxr_runtime_spec(1);
  size_t done = 0;
  soxr_error_t error =
      soxr_oneshot(audio.rate_hz, rate_hz, 1, audio.samples.data(), audio.samples.size(), nullptr,
                   out.samples.data(), out.samples.size(), &done, &io, &quality, &runtime);
  if (error) throw std::runtime_error(std::string("resample: ") + error);
  out.samples.resize(done);
  return out;
}

}  // namespace phonoscope::audio
