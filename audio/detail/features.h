// Short-time features of a speech signal, one value per hop: the levels the pause and
// syllable-nucleus detectors work on, spectral flux and periodicity (voicing).
// Used inside the audio library and by its tests.
#pragma once

#include <vector>

#include "audio/audio.h"

namespace phonoscope::audio {

struct Features {
  double hop_s = 0;                // frame i is centred on time i * hop_s
  std::vector<float> speech_db;    // energy in the speech band, dB re a full-scale sine * 2
  std::vector<float> vowel_db;     // energy in the formant band, same reference
  std::vector<float> flux;         // spectral flux: mean rise of the band levels, dB
  std::vector<float> periodicity;  // normalised autocorrelation peak in the pitch range, 0..1
  size_t size() const { return speech_db.size(); }
  double time_s(size_t i) const { return i * hop_s; }
};

// Hann-windowed FFT frames (FFTW, plans made once per call and reused for every frame).
// Periodicity is the highest normalised autocorrelation of the frame in the pitch lag range
// (1 periodic, about 0 noise). `audio` may have any rate.
Features shortTimeFeatures(const Audio& audio, const AnalysisOptions& options);

}  // namespace phonoscope::audio
