// Short-time analysis with FFTW: one zero-padded real FFT per hop gives the band levels and
// the flux; an inverse FFT of the power spectrum gives the autocorrelation for periodicity.
#include "audio/detail/features.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace phonoscope::audio {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kFluxBands = 24;         // mel-spaced bands across the speech band
constexpr double kPowerFloor = 1e-12;  // -120 dB: digital silence

// The FFTW planner is not thread-safe; execution of distinct plans is.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

// A forward real FFT and an inverse of a power spectrum, planned once, executed per frame.
class FftPair {
 public:
  explicit FftPair(int n) : n_(n) {
    time_ = fftwf_alloc_real(n);
    spectrum_ = fftwf_alloc_complex(n / 2 + 1);
    std::lock_guard<std::mutex> lock(plannerMutex());
    forward_ = fftwf_plan_dft_r2c_1d(n, time_, spectrum_, FFTW_ESTIMATE);
    inverse_ = fftwf_plan_dft_c2r_1d(n, spectrum_, time_, FFTW_ESTIMATE);
  }
  ~FftPair() {
    std::lock_guard<std::mutex> lock(plannerMutex());
    fftwf_destroy_plan(forward_);
    fftwf_destroy_plan(inverse_);
    fftwf_free(time_);
    fftwf_free(spectrum_);
  }
  FftPair(const FftPair&) = delete;
  FftPair& operator=(const FftPair&) = delete;

  float* time() { return time_; }
  fftwf_complex* spectrum() { return spectrum_; }
  void forward() { fftwf_execute(forward_); }
  void inverse() { fftwf_execute(inverse_); }
  int size() const { return n_; }

 private:
  int n_;
  float* time_;
  fftwf_complex* spectrum_;
  fftwf_plan forward_, inverse_;
};

double hzToMel(double hz) { return 2595 * std::log10(1 + hz / 700); }
double melToHz(double mel) { return 700 * (std::pow(10, mel / 2595) - 1); }

struct BinRange {
  int first, last;  // inclusive
};

BinRange bins(double low_hz, double high_hz, double rate_hz, int fft_size) {
  int top = fft_size / 2;
  int first = std::clamp(static_cast<int>(std::ceil(low_hz * fft_size / rate_hz)), 1, top);
  int last = std::clamp(static_cast<int>(std::floor(high_hz * fft_size / rate_hz)), 0, top);
  return {first, std::max(first, last)};
}

// Power in a bin range, scaled so a full-scale sine reads 0.5 (Parseval, one-sided).
double bandPower(const std::vector<float>& power, BinRange r, double scale) {
  double sum = 0;
  for (int k = r.first; k <= r.last; ++k) sum += power[k];
  return sum * scale;
}

float decibels(double power) { return static_cast<float>(10 * std::log10(power + kPowerFloor)); }

// Highest normalised cross-correlation between the frame's start and its copy delayed by a
// lag in [lag_min, lag_max]: r(tau) / sqrt(E(x[0..N-tau)) E(x[tau..N))), with r(tau) from the
// inverse FFT of the power spectrum of the unwindowed, zero-padded, mean-removed frame.
// 1 for a periodic frame, near 0 for noise.
// `head` and `tail` are scratch space of window + 1 values: energies of x[0..m) and x[m..N).
double periodicity(FftPair& fft, const std::vector<float>& samples, long start, int window,
                   int lag_min, int lag_max, std::vector<double>& head, std::vector<double>& tail) {
  float* x = fft.time();
  double mean = 0;
  for (int n = 0; n < window; ++n) {
    long s = start + n;
    x[n] = (s >= 0 && s < static_cast<long>(samples.size())) ? samples[s] : 0.0f;
    mean += x[n];
  }
  mean /= window;
  head[0] = 0;
  for (int n = 0; n < window; ++n) {
    x[n] -= static_cast<float>(mean);
    head[n + 1] = head[n] + double(x[n]) * x[n];
  }
  const double energy = head[window];
  if (energy <= kPowerFloor * window) return 0;
  for (int m = 0; m <= window; ++m) tail[m] = energy - head[m];
  std::fill(x + window, x + fft.size(), 0.0f);
  fft.forward();
  fftwf_complex* X = fft.spectrum();
  for (int k = 0; k <= fft.size() / 2; ++k) {
    X[k][0] = X[k][0] * X[k][0] + X[k][1] * X[k][1];
    X[k][1] = 0;
  }
  fft.inverse();  // x[tau] = fft_size * r(tau)
  double best = 0;
  for (int lag = lag_min; lag <= lag_max; ++lag) {
    double norm = std::sqrt(head[window - lag] * tail[lag]);
    if (norm > 0) best = std::max(best, x[lag] / (fft.size() * norm));
  }
  return std::min(best, 1.0);
}

// Everything about the frames that does not change from one frame to the next.
struct FrameLayout {
  int window = 0, hop = 0, fft_size = 1;
  std::vector<float> hann;
  double scale = 0;  // bandPower scale for the Hann-windowed FFT
  BinRange speech{}, vowel{};
  std::vector<BinRange> flux_bands;
  int lag_min = 0, lag_max = 0;
};

FrameLayout layoutFor(double rate, const AnalysisOptions& o) {
  FrameLayout l;
  l.window = std::max(16, static_cast<int>(std::lround(o.window_s * rate)));
  l.hop = std::max(1, static_cast<int>(std::lround(o.hop_s * rate)));
  while (l.fft_size < 2 * l.window) l.fft_size *= 2;  // room for a linear autocorrelation
  double window_energy = 0;
  for (int n = 0; n < l.window; ++n) {
    l.hann.push_back(static_cast<float>(0.5 - 0.5 * std::cos(2 * kPi * (n + 0.5) / l.window)));
    window_energy += l.hann[n] * l.hann[n];
  }
  l.scale = 2.0 / (static_cast<double>(l.fft_size) * window_energy);
  l.speech = bins(o.speech_low_hz, o.speech_high_hz, rate, l.fft_size);
  l.vowel = bins(o.vowel_low_hz, o.vowel_high_hz, rate, l.fft_size);
  const double mel_low = hzToMel(o.speech_low_hz), mel_high = hzToMel(o.speech_high_hz);
  auto edge = [&](int b) { return melToHz(mel_low + (mel_high - mel_low) * b / kFluxBands); };
  for (int b = 0; b < kFluxBands; ++b)
    l.flux_bands.push_back(bins(edge(b), edge(b + 1), rate, l.fft_size));
  l.lag_min = std::max(1, static_cast<int>(std::floor(rate / o.pitch_max_hz)));
  l.lag_max = std::min(l.window / 2, static_cast<int>(std::ceil(rate / o.pitch_min_hz)));
  return l;
}

// Power spectrum of the Hann-windowed frame starting at sample `start` (zero outside).
void windowedPower(FftPair& fft, const FrameLayout& l, const std::vector<float>& samples,
                   long start, std::vector<float>& power) {
  float* x = fft.time();
  for (int n = 0; n < l.window; ++n) {
    long s = start + n;
    x[n] = (s >= 0 && s < static_cast<long>(samples.size())) ? samples[s] * l.hann[n] : 0.0f;
  }
  std::fill(x + l.window, x + l.fft_size, 0.0f);
  fft.forward();
  const fftwf_complex* X = fft.spectrum();
  for (int k = 0; k <= l.fft_size / 2; ++k) power[k] = X[k][0] * X[k][0] + X[k][1] * X[k][1];
}

// Frames first..last of `f`: their levels, their flux bands' levels (band_db, kFluxBands
// per frame) and their periodicity. Frames are independent: ranges run on threads of
// their own, each with its own FFTs.
void analyseFrames(const Audio& audio, const FrameLayout& l, std::size_t first, std::size_t last, Features& f,
                   std::vector<float>& band_db) {
  FftPair spectrum(l.fft_size), autocorrelation(l.fft_size);
  std::vector<float> power(l.fft_size / 2 + 1);
  std::vector<double> head(l.window + 1), tail(l.window + 1);
  for (std::size_t i = first; i < last; ++i) {
    const long start = static_cast<long>(i * l.hop) - l.window / 2;  // centred on i * hop
    windowedPower(spectrum, l, audio.samples, start, power);
    f.speech_db[i] = decibels(bandPower(power, l.speech, l.scale));
    f.vowel_db[i] = decibels(bandPower(power, l.vowel, l.scale));
    for (int b = 0; b < kFluxBands; ++b)
      band_db[i * kFluxBands + b] = decibels(bandPower(power, l.flux_bands[b], l.scale));
    f.periodicity[i] = static_cast<float>(periodicity(autocorrelation, audio.samples, start,
                                                      l.window, l.lag_min, l.lag_max, head, tail));
  }
}

}  // namespace

Features shortTimeFeatures(const Audio& audio, const AnalysisOptions& o) {
  const FrameLayout l = layoutFor(audio.rate_hz, o);
  const size_t frames = audio.samples.size() / l.hop + 1;
  Features f;
  f.hop_s = l.hop / audio.rate_hz;
  f.speech_db.resize(frames);
  f.vowel_db.resize(frames);
  f.flux.resize(frames);
  f.periodicity.resize(frames);
  std::vector<float> band_db(frames * kFluxBands);
  // A thread per core for long tracks (a minute of speech is 6,000 frames).
  const std::size_t threads = frames < 2000 ? 1 : std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t)
    workers.emplace_back(analyseFrames, std::cref(audio), std::cref(l), frames * t / threads,
                         frames * (t + 1) / threads, std::ref(f), std::ref(band_db));
  analyseFrames(audio, l, 0, frames / threads, f, band_db);
  for (std::thread& w : workers) w.join();
  // The flux: the mean rise of the band levels from the frame before (silence before the first).
  for (size_t i = 0; i < frames; ++i) {
    double rise = 0;
    for (int b = 0; b < kFluxBands; ++b) {
      const float before = i ? band_db[(i - 1) * kFluxBands + b] : decibels(0);
      rise += std::max(0.0f, band_db[i * kFluxBands + b] - before);
    }
    f.flux[i] = static_cast<float>(rise / kFluxBands);
  }
  return f;
}

}  // namespace phonoscope::audio
