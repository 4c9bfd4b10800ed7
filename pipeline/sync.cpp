// The sync stage: tension tracks from the sound track and phones (a transcript aligned,
// or timings), fitted keys, or the sound alone.
#include "pipeline/pipeline.h"

#include "common/frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phonoscope::pipeline {
namespace sm = speechmap;

namespace {

void note(const SyncOptions& options, const std::string& text) {
  if (options.notes) options.notes(text);
}

void progress(const SyncOptions& options, double fraction) {
  if (options.progress) options.progress(fraction);
}

const sm::VisemeTable& table(const SyncOptions& options) {
  return options.visemes ? *options.visemes : sm::defaultVisemeTable();
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

void markAccents(sm::ExposureSheet& sheet, const audio::Analysis& analysis) {
  for (const audio::Accent& a : analysis.accents)
    if (a.frame >= 0 && a.frame < int(sheet.rows.size())) sheet.rows[a.frame].accent = a.strength;
}

// The phonetic tracks of `phones` over the sound's frames, their sheet and viseme hints.
Sync phoneticSync(const audio::Audio& sound, const std::vector<sm::PhoneInterval>& phones,
                  const SyncOptions& options, double fps) {
  const int frames = soundFrames(sound, fps);
  Sync sync;
  sync.phones = phones;
  sync.keys = sm::phoneticTracks(phones, table(options), fps, frames, options.phonetic);
  sync.tracks = sm::sampleTracks(sync.keys, fps, frames, "phonetic");
  sync.tracks.visemes = sm::frameVisemes(phones, table(options), fps, frames);
  sync.sheet = sm::phoneticExposureSheet(phones, table(options), fps, frames, sync.keys);
  if (options.exposure_sheet) markAccents(sync.sheet, audio::analyse(sound, fps));
  progress(options, 1.0);
  return sync;
}

// Fitted keys moved by `shift` frames must leave some key inside the clip.
void requireKeysInside(const std::vector<sm::FittedKey>& keys, int shift, int frames, const std::string& origin) {
  const bool inside = std::any_of(keys.begin(), keys.end(), [&](const sm::FittedKey& k) {
    return k.frame + shift >= 0 && k.frame + shift < frames;
  });
  if (!inside)
    throw std::runtime_error(origin + ": keys moved by " + std::to_string(shift) +
                             " frames all fall outside the clip's frames 0.." + std::to_string(frames - 1));
}

int avShift(const SyncOptions& options, const std::vector<sm::FittedKey>& keys, const audio::Analysis& analysis,
            double fps, int frames, const std::string& origin) {
  const sm::MouthSeries mouth = sm::measureTracks(sm::sampleTracks(sm::fittedTracks(keys), fps, frames, ""),
                                                  face::MouthModel(face::defaultRig()));
  const sm::AvOffset offset = sm::estimateAvOffset(mouth.opening_mm, analysis.opening, int(std::lround(0.2 * fps)));
  char text[128];
  std::snprintf(text, sizeof text, "audio-visual offset: video %+d frame(s) against the sound (r = %.2f)",
                offset.lag_frames, offset.correlation);
  note(options, text);
  const int shift = options.av_offset == SyncOptions::AvOffset::Correct ? -offset.lag_frames
                    : options.av_offset == SyncOptions::AvOffset::Shift  ? options.av_shift_frames
                                                                          : 0;
  if (shift == 0) return 0;
  requireKeysInside(keys, shift, frames, origin);
  note(options, "keys moved by " + std::to_string(shift) + " frame(s)");
  return shift;
}

}  // namespace

int soundFrames(const audio::Audio& sound, double fps) { return common::frameCount(sound.duration_s(), fps); }

recognition::Alignment alignTranscript(const audio::Audio& sound, const std::string& transcript, const Notes& notes) {
  const audio::Audio speech = sound.rate_hz == 16000 ? sound : audio::resample(sound, 16000);
  recognition::Aligner aligner;
  recognition::Alignment alignment = aligner.align(speech.samples, speech.rate_hz, transcript);
  if (!alignment.guessed_words.empty() && notes) {
    std::string words;
    for (const std::string& w : alignment.guessed_words) words += (words.empty() ? "" : ", ") + w;
    notes("not in the dictionary, pronunciation guessed: " + words);
  }
  return alignment;
}

Sync syncFromTranscript(const audio::Audio& sound, const std::string& transcript, const SyncOptions& options) {
  progress(options, 0.2);
  const recognition::Alignment alignment = alignTranscript(sound, transcript, options.notes);
  progress(options, 0.8);
  Sync sync = phoneticSync(sound, alignment.phones, options, options.fps.value_or(25.0));
  sync.words = alignment.words;
  return sync;
}

Sync syncFromPhones(const audio::Audio& sound, const std::vector<sm::PhoneInterval>& phones,
                    const SyncOptions& options, const std::string& origin) {
  const double fps = options.fps.value_or(25.0);
  if (!phones.empty() && phones.back().end_s > sound.duration_s() + 1.0 / fps)
    throw std::runtime_error(origin + ": phones run to " + seconds(phones.back().end_s) +
                             ", past the end of the audio (" + seconds(sound.duration_s()) + ")");
  std::vector<std::string> labels;
  for (const auto& p : phones) labels.push_back(p.phone);
  const std::vector<std::string> unknown = sm::unknownPhones(labels, table(options));
  if (!unknown.empty()) {
    std::string list;
    for (const std::string& u : unknown) list += (list.empty() ? "'" : ", '") + u + "'";
    throw std::runtime_error(origin + ": phones not in the viseme table: " + list);
  }
  return phoneticSync(sound, phones, options, fps);
}

Sync syncFromFit(const audio::Audio& sound, const std::vector<sm::FittedKey>& keys, const SyncOptions& options,
                 const std::string& origin) {
  const double traced = sm::fittedKeysFps(keys);
  if (traced > 0 && options.fps && std::fabs(traced - *options.fps) > 0.005 * traced)
    throw std::runtime_error(origin + ": keys were traced at " + std::to_string(std::lround(traced)) +
                             " fps (frame / time_s) but --fps is " + std::to_string(std::lround(*options.fps)));
  const double fps = options.fps.value_or(traced > 0 ? traced : 25.0);
  const int frames = soundFrames(sound, fps);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].frame >= frames)
      throw std::runtime_error(origin + ": keys[" + std::to_string(i) + "] at frame " + std::to_string(keys[i].frame) +
                               " is past the audio's last frame (" + std::to_string(frames - 1) + ")");
  if (options.av_offset == SyncOptions::AvOffset::Shift && options.av_shift_frames != 0)
    requireKeysInside(keys, options.av_shift_frames, frames, origin);  // before the work
  const audio::Analysis analysis = audio::analyse(sound, fps);
  progress(options, 0.5);
  Sync sync;
  sync.keys = sm::fittedTracks(keys, avShift(options, keys, analysis, fps, frames, origin));
  sync.tracks = sm::sampleTracks(sync.keys, fps, frames, "fitted");
  sync.sheet = sm::blankExposureSheet(fps, frames);
  for (const auto& [name, track] : sync.keys)
    for (const sm::TensionKey& k : track.keys)
      if (k.frame < frames) sync.sheet.rows[k.frame].key = true;
  markAccents(sync.sheet, analysis);
  progress(options, 1.0);
  return sync;
}

std::vector<sm::FittedKey> fittedKeys(const fitting::FitResult& fit) {
  std::vector<sm::FittedKey> keys;
  for (const fitting::KeyFit& k : fit.keys) {
    sm::FittedKey key;
    key.frame = k.frame;
    key.time_s = k.time_s;
    key.tensions = k.tensions;
    key.residual_mm = k.residual_mm;
    key.converged = k.converged;
    keys.push_back(std::move(key));
  }
  return keys;
}

Sync syncFromKeys(const audio::Audio& sound, const keys::KeySet& keys, const SyncOptions& options,
                  const std::string& origin) {
  const face::MouthModel model(face::defaultRig());
  const fitting::FitResult fit = fitting::fitKeys(keys, model, {}, origin);
  if (fit.summary.unconverged > 0)
    note(options, std::to_string(fit.summary.unconverged) + " key(s) did not converge; see phonoscope fit");
  return syncFromFit(sound, fittedKeys(fit), options, origin);
}

Sync syncFromAudio(const audio::Audio& sound, const SyncOptions& options) {
  const double fps = options.fps.value_or(25.0);
  const int frames = soundFrames(sound, fps);
  const audio::Analysis analysis = audio::analyse(sound, fps);
  sm::AudioJawOptions jaw;
  const auto open = table(options).preset("open");
  if (open.count("jaw")) jaw.jaw_open = open.at("jaw");
  jaw.articulation = options.phonetic.articulation;
  jaw.lead_frames = options.phonetic.lead_frames;
  Sync sync;
  sync.tracks = sm::FrameTracks{fps, frames, "audio", {{"jaw", sm::audioJaw(analysis.opening, jaw)}}, {}};
  for (int f = 0; f < frames; ++f) sync.keys["jaw"].add({f, sync.tracks.tracks["jaw"][f], sm::Ease::Linear});
  sync.sheet = sm::blankExposureSheet(fps, frames);
  markAccents(sync.sheet, analysis);
  progress(options, 1.0);
  return sync;
}

}  // namespace phonoscope::pipeline
