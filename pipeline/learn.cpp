// The learning stage: a clip of footage made ready to learn from (speechmap/learn.h):
// traced on every frame, fitted, its phones aligned, its sound analysed.
#include "pipeline/pipeline.h"

#include "common/frames.h"

#include <algorithm>
#include <stdexcept>

namespace phonoscope::pipeline {
namespace {

keys::KeySet everyFrame(const LearningSource& source) {
  if (!source.keys.empty()) return keys::readKeysFile(source.keys);
  TraceRequest trace;
  trace.video = source.video;
  trace.choice = KeyChoice::AllFrames;
  return traceKeys(trace).keys;
}

std::vector<speechmap::PhoneInterval> phonesOf(const LearningSource& source, const audio::Audio* sound,
                                               const Notes& notes) {
  if (!source.phonemes.empty()) return speechmap::readPhoneFile(source.phonemes);
  if (source.transcript.empty()) throw std::runtime_error(source.name + ": give a transcript or phone timings");
  if (!sound) throw std::runtime_error(source.name + ": a transcript needs the sound (a video or audio)");
  return alignTranscript(*sound, source.transcript, notes).phones;
}

}  // namespace

speechmap::LearningClip learningClip(const LearningSource& source, const Notes& notes) {
  if (source.video.empty() && source.keys.empty()) throw std::runtime_error(source.name + ": give a video or keys");
  const std::string soundFile = !source.audio.empty() ? source.audio : source.video;
  std::optional<audio::Audio> sound;
  if (!soundFile.empty()) sound = audio::readSoundTrack(soundFile);
  const keys::KeySet traced = everyFrame(source);
  const fitting::FitResult fit = fitting::fitKeys(traced, face::MouthModel(face::defaultRig()), {}, source.name);
  speechmap::LearningClip clip;
  clip.name = source.name;
  const int lastKey = traced.keys.empty() ? 0 : traced.keys.back().frame + 1;
  const int frames = sound ? std::max(soundFrames(*sound, traced.fps), lastKey) : lastKey;
  clip.mouth = speechmap::sampleTracks(speechmap::fittedTracks(fittedKeys(fit)), traced.fps, frames, "fitted");
  clip.phones = phonesOf(source, sound ? &*sound : nullptr, notes);
  if (sound) clip.sound_opening = audio::analyse(*sound, traced.fps).opening;
  return clip;
}

}  // namespace phonoscope::pipeline
