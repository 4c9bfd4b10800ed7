// The sync stage: tension tracks from the sound track and phones (a transcript aligned,
// or timings), fitted keys, or the sound alone.
#include "pipeline/pipeline.h"

#include "common/frames.h"
#include "face/measurements.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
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

const face::MouthModel& mouthModel() {
  static const face::MouthModel model(face::defaultRig());
  return model;
}

// The frames a phone's shape is keyed at when shapes lead the sound by `lead` frames, kept
// within a frame of the phone's own (where the sealing rule looks).
std::vector<int> ledFrames(std::vector<int> frames, double lead) {
  const int shift = int(std::lround(std::clamp(lead, -1.0, 1.0)));
  for (int& f : frames) f = std::max(0, f - shift);
  return frames;
}

// The keys' frames at `fps` when they were traced at `traced` frames a second (time kept;
// of keys landing on one frame, the first stays).
std::vector<sm::FittedKey> retimed(const std::vector<sm::FittedKey>& keys, double traced, double fps) {
  if (!(traced > 0) || std::fabs(traced - fps) <= 0.005 * traced) return keys;
  std::vector<sm::FittedKey> out;
  for (sm::FittedKey k : keys) {
    k.frame = int(std::lround(k.frame / traced * fps));
    if (out.empty() || k.frame > out.back().frame) out.push_back(k);
  }
  return out;
}

// The fitted keys' closures (relative to the speaker's closed level, no phones needed).
std::vector<int> keyClosures(const std::vector<sm::FittedKey>& keys) {
  std::vector<int> frames;
  std::vector<double> opening;
  for (const sm::FittedKey& k : keys) {
    frames.push_back(k.frame);
    opening.push_back(face::measureMouth(mouthModel(), k.tensions).height_mm);
  }
  return sm::closuresOf(frames, opening);
}

// The closures within a frame of a /m b p/.
std::vector<int> confirmed(const std::vector<int>& closures, const std::vector<int>& bilabials) {
  std::vector<int> out;
  for (int c : closures)
    for (int b : bilabials)
      if (std::abs(c - b) <= 1) {
        out.push_back(c);
        break;
      }
  return out;
}

// The phonetic tracks of `phones` over the sound's frames, their sheet and viseme hints.
// The phonetic options: the caller's, or the table's timing with the sound's emphasis.
sm::PhoneticOptions phoneticOptions(const audio::Audio& sound, const std::vector<sm::PhoneInterval>& phones,
                                    const SyncOptions& options, double fps) {
  if (options.phonetic) return *options.phonetic;
  sm::PhoneticOptions o = sm::timedOptions(table(options).timing, fps);
  const sm::VisemeTiming& t = table(options).timing;
  if (t.loudness_gain != 0 || t.duration_gain != 0)
    o.emphasis = sm::emphasisOf(phones, table(options), audio::analyse(sound, fps).opening, fps);
  return o;
}

Sync phoneticSync(const audio::Audio& sound, const std::vector<sm::PhoneInterval>& phones,
                  const SyncOptions& options, double fps) {
  const int frames = soundFrames(sound, fps);
  const sm::PhoneticOptions phonetic = phoneticOptions(sound, phones, options, fps);
  Sync sync;
  sync.phones = phones;
  sync.keys = sm::phoneticTracks(phones, table(options), fps, frames, phonetic);
  sync.tracks = sm::sampleTracks(sync.keys, fps, frames, "phonetic");
  sync.tracks.visemes = sm::frameVisemes(phones, table(options), fps, frames);
  sync.sheet = sm::phoneticExposureSheet(phones, table(options), fps, frames, sync.keys);
  sm::sealLips(sync.tracks, ledFrames(sm::bilabialFrames(phones, fps), phonetic.lead_frames), mouthModel());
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
  const sm::MouthSeries mouth = sm::measureTracks(sm::sampleTracks(sm::fittedTracks(keys), fps, frames, ""), mouthModel());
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
  if (notes) notes("alignment: " + recognition::alignmentSummary(alignment));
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

Sync syncFromFit(const audio::Audio& sound, const std::vector<sm::FittedKey>& traced_keys, const SyncOptions& options,
                 const std::string& origin) {
  const double traced = sm::fittedKeysFps(traced_keys);
  const double fps = options.fps.value_or(traced > 0 ? traced : 25.0);
  const std::vector<sm::FittedKey> keys = retimed(traced_keys, traced, fps);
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
  const int shift = avShift(options, keys, analysis, fps, frames, origin);
  sync.keys = sm::fittedTracks(keys, shift);
  sync.tracks = sm::sampleTracks(sync.keys, fps, frames, "fitted");
  for (const sm::FittedKey& k : keys)
    if (k.frame + shift >= 0 && k.frame + shift < frames) sync.tracks.key_frames.push_back(k.frame + shift);
  // Closures: found in the keys; with phones, those at the /m b p/ (and any the keys missed).
  std::vector<int> closures = keyClosures(keys);
  for (int& f : closures) f += shift;
  const std::vector<int> bilabials = sm::bilabialFrames(options.confirming_phones, fps);
  if (!bilabials.empty()) closures = confirmed(closures, bilabials);
  sm::sealLips(sync.tracks, closures, mouthModel(), 0);
  sm::sealLips(sync.tracks, bilabials, mouthModel());
  sync.sheet = sm::blankExposureSheet(fps, frames);
  for (int f : sync.tracks.key_frames) sync.sheet.rows[f].key = true;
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
  const fitting::FitResult fit = fitting::fitKeys(keys, mouthModel(), {}, origin);
  if (fit.summary.unconverged > 0)
    note(options, std::to_string(fit.summary.unconverged) + " key(s) did not converge; see phonoscope fit");
  return syncFromFit(sound, fittedKeys(fit), options, origin);
}

Sync syncFromRecognition(const audio::Audio& sound, Recognizer recognizer, const SyncOptions& options) {
  const audio::Audio speech = sound.rate_hz == 16000 ? sound : audio::resample(sound, 16000);
  recognition::Aligner aligner;
  progress(options, 0.2);
  recognition::Alignment heard;
  if (recognizer == Recognizer::Phones) heard.phones = aligner.recognisePhones(speech.samples, speech.rate_hz);
  else heard = aligner.recogniseWords(speech.samples, speech.rate_hz);
  std::string words;
  for (const recognition::WordInterval& w : heard.words) words += (words.empty() ? "" : " ") + w.word;
  note(options, recognizer == Recognizer::Phones ? "recognised " + std::to_string(heard.phones.size()) + " phones"
                                                 : "recognised: " + (words.empty() ? "no words" : words));
  progress(options, 0.8);
  Sync sync = phoneticSync(sound, heard.phones, options, options.fps.value_or(25.0));
  sync.words = heard.words;
  return sync;
}

Sync syncFromAudio(const audio::Audio& sound, const SyncOptions& options) {
  const double fps = options.fps.value_or(25.0);
  const int frames = soundFrames(sound, fps);
  const audio::Analysis analysis = audio::analyse(sound, fps);
  sm::AudioJawOptions jaw;
  const auto open = table(options).preset("open");
  if (open.count("jaw")) jaw.jaw_open = open.at("jaw");
  const sm::PhoneticOptions phonetic = options.phonetic.value_or(sm::timedOptions(table(options).timing, fps));
  jaw.articulation = phonetic.articulation;
  jaw.lead_frames = phonetic.lead_frames;
  Sync sync;
  sync.tracks.fps = fps, sync.tracks.frame_count = frames, sync.tracks.method = "audio";
  sync.tracks.tracks["jaw"] = sm::audioJaw(analysis.opening, jaw);
  // The sound's closures (its quiet dips between syllables, as a trace's) sealed.
  std::vector<int> all(frames);
  std::iota(all.begin(), all.end(), 0);
  sm::sealLips(sync.tracks, sm::closuresOf(all, sm::measureTracks(sync.tracks, mouthModel()).opening_mm),
               mouthModel(), 0);
  for (int f = 0; f < frames; ++f) sync.keys["jaw"].add({f, sync.tracks.tracks["jaw"][f], sm::Ease::Linear});
  sync.sheet = sm::blankExposureSheet(fps, frames);
  markAccents(sync.sheet, analysis);
  progress(options, 1.0);
  return sync;
}

}  // namespace phonoscope::pipeline
