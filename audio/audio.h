// The sound track side of Phonoscope (SPEC 5, thesis 5.3.1 and 5.6.1): reads a dialogue
// recording and finds what the animator marks on the exposure sheet before drawing a
// mouth: the accents (syllable nuclei) with their frame numbers, the pauses and the voiced
// stretches, plus an audio-only estimate of the mouth opening on every frame.
//
// Frames are counted from 0; frame n spans [n / fps, (n + 1) / fps) seconds (common/frames.h).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace phonoscope::audio {

// Mono audio: samples in -1..1 at rate_hz.
struct Audio {
  std::vector<float> samples;
  double rate_hz = 0;
  double duration_s() const { return rate_hz > 0 ? samples.size() / rate_hz : 0.0; }
};

// The longest sound track read: 2^28 samples a channel (4.7 hours at 16 kHz, 1.6 hours at
// 48 kHz), 1 GiB as floats.
inline constexpr long long kMaxSamples = 1LL << 28;

// Throws "path: longer than 268435456 samples (N s at R Hz), the limit of a sound track"
// when `samples` is past kMaxSamples.
void requireSampleLimit(double samples, double rate_hz, const std::string& path);

struct ReadOptions {
  double raw_rate_hz = 0;  // not 0: the file is headerless 16-bit little-endian PCM at this rate
  int raw_channels = 1;    // channel count of a headerless file
};

// Reads any file libsndfile reads (WAV, FLAC, OGG/Vorbis, AIFF, ...), any rate and channel
// count (rates 1 kHz..1 MHz), downmixed to mono. Throws std::runtime_error("path: problem")
// for a missing, empty, truncated or non-audio file, a sample rate of 0 or out of range, no
// samples, non-finite samples, or more than kMaxSamples (checked before they are read when
// the header tells).
Audio readAudio(const std::string& path, const ReadOptions& options = {});

// Thrown by readAudio when libsndfile does not know the file's format at all.
struct UnknownFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The sound of any file: readAudio's formats, else the first audio stream of anything the
// ffmpeg program decodes (video files such as the actor's .mpg or .mp4), at 16 kHz mono.
// Throws "path: problem" when neither can read it.
Audio readSoundTrack(const std::string& path);

// Averages interleaved channels into one: out[i] = sum_c in[i * channels + c] / channels.
std::vector<float> downmix(const std::vector<float>& interleaved, int channels);

// Band-limited resampling (libsoxr, high quality): content below both Nyquist frequencies
// is kept, content above the new Nyquist is removed rather than aliased.
Audio resample(const Audio& audio, double rate_hz);

// Parameters of the analysis. The defaults suit speech at any level and frame rate.
struct AnalysisOptions {
  // Short-time frames.
  double analysis_rate_hz = 16000;  // audio is resampled to this rate first
  double hop_s = 0.010;             // spacing of the frames
  double window_s = 0.032;          // Hann window length of a frame

  // Bands and pitch range.
  double speech_low_hz = 100;    // speech band (pauses) from...
  double speech_high_hz = 7000;  // ... to
  double vowel_low_hz = 300;     // formant band, F1 and F2 (nuclei, opening) from...
  double vowel_high_hz = 2500;   // ... to
  double pitch_min_hz = 70;      // pitch range searched for periodicity, from...
  double pitch_max_hz = 400;     // ... to

  // Voicing: periodicity hysteresis.
  double voicing_on = 0.50;    // periodicity to enter a voiced stretch...
  double voicing_off = 0.35;   // ... and to stay in one
  double min_voiced_s = 0.03;  // shorter voiced stretches are dropped

  // Pauses: level hysteresis, relative to the track's noise floor and speech level.
  double silence_margin_db = 10;      // silent below noise floor + margin...
  double silence_depth_db = 50;      // ... or below speech level - depth, the higher
  double silence_hysteresis_db = 4;  // speech resumes this much above that level
  double min_pause_s = 0.15;         // shorter silences (stop closures) are not pauses
  double min_speech_s = 0.04;        // shorter bursts inside a pause are ignored

  // Accents: peaks of the formant-band level.
  double min_accent_dip_db = 2.0;      // dip needed between neighbouring nuclei
  double min_accent_spacing_s = 0.09;  // at most about 11 syllables a second
  double accent_floor_db = 25;         // nuclei this far below the speech level are ignored
  double nucleus_plateau_db = 6;       // an accent sits mid-way along its peak's top 6 dB

  // Opening estimate.
  double opening_range_db = 20;       // formant-band level range mapped onto 0..1
  double opening_smoothing_s = 0.02;  // time constant of the jaw's inertia
};

// A syllable nucleus: where the animator puts an open-mouth key.
struct Accent {
  double time_s = 0;
  int frame = 0;
  double strength = 0;  // amplitude relative to the strongest accent of the track, 0..1
  double onset_s = 0;   // the syllable's onset: steepest spectral rise before the nucleus
};

struct Interval {
  double start_s = 0, end_s = 0;
};

struct Analysis {
  double fps = 0, duration_s = 0;
  std::vector<Accent> accents;   // in time order, never inside a pause
  std::vector<Interval> pauses;  // silences, including leading and trailing ones
  std::vector<Interval> voiced;  // periodic (voiced) stretches
  std::vector<double> opening;   // per frame, 0 closed .. 1 widest: audio-only mouth opening
};

// Finds accents, pauses, voiced stretches and the opening estimate at `fps` frames a second.
// Throws std::invalid_argument for fps <= 0, no samples, a rate outside 1 kHz..1 MHz or
// inconsistent options (empty bands, hop longer than the window, ...).
Analysis analyse(const Audio& audio, double fps, const AnalysisOptions& options = {});

// Writers (text in, text out; the caller chooses the file).
std::string analysisJson(const Analysis& analysis);   // {"fps":..,"duration_s":..,"accents":..}
std::string analysisTsv(const Analysis& analysis);    // one row per accent
std::string exposureSheet(const Analysis& analysis);  // one row per frame

}  // namespace phonoscope::audio
