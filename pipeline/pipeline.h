// The pipeline (SPEC 1) as functions on typed data: each stage takes what the one before
// made and returns what the next one needs, in one process, with no file between them.
// The subcommands are thin shells over these; `run`, `demo` and `batch` compose them.
//
//   video --traceKeys--> keys --fitKeys (fitting/)--> fit --syncFromFit--> tracks
//   sound + transcript --syncFromTranscript--> tracks        (aligned with recognition/)
//   sound + phone timings --syncFromPhones--> tracks
//   sound alone --syncFromRecognition--> tracks              (phones PocketSphinx hears)
//   sound alone --syncFromAudio--> tracks                    (the jaw follows the sound)
//   tracks --renderTracks--> clip (render/)
//
// Uses every stage library: audio, keys, trace, fitting, recognition, speechmap, face,
// render; common for files and processes.
#pragma once

#include "audio/audio.h"
#include "face/character.h"
#include "face/face_model.h"
#include "face/identity.h"
#include "fitting/fit.h"
#include "keys/keys.h"
#include "recognition/align.h"
#include "render/render.h"
#include "render/variation.h"
#include "speechmap/learn.h"
#include "speechmap/speechmap.h"
#include "trace/trace.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phonoscope::pipeline {

// What a stage says on the way (a guessed pronunciation, a key that did not converge,
// the audio-visual offset): one line each, for the caller to show or drop.
using Notes = std::function<void(const std::string&)>;
using Progress = std::function<void(double)>;  // 0..1

// ---- Trace: video of the actor -> mouth keys ------------------------------------------

enum class KeyChoice { AtAccents, AllFrames, Every };

struct TraceRequest {
  std::string video;
  std::string landmark_model = trace::kDefaultLandmarkModel;
  KeyChoice choice = KeyChoice::AtAccents;
  int every = 0;  // KeyChoice::Every: a key every this many frames
  trace::TraceOptions options;
  Progress progress;
};

struct TracedKeys {
  trace::Trace trace;              // every frame's 68 points
  keys::KeySet keys;               // the chosen frames
  std::vector<int> faceless;       // frames without a face (skipped)
  double trace_seconds = 0;        // the tracing alone, without the model's loading
};

// Loads the landmark model (the sound's accents are found meanwhile), traces every frame
// and keeps the chosen ones. Throws "video: problem".
TracedKeys traceKeys(const TraceRequest& request);

// ---- Sync: a sound track and a source of keys -> tension tracks ------------------------

struct SyncOptions {
  std::optional<double> fps;              // default 25 (fitted keys: their own rate)
  // Lead, closed holds, articulation, coarticulation; empty: as the table's timing says, with
  // each vowel's emphasis from the sound (speechmap::emphasisOf).
  std::optional<speechmap::PhoneticOptions> phonetic;
  const speechmap::VisemeTable* visemes = nullptr;  // default: the built-in table
  enum class AvOffset { Report, Correct, Shift } av_offset = AvOffset::Report;  // fitted keys
  int av_shift_frames = 0;                // AvOffset::Shift
  bool exposure_sheet = false;            // also fill Sync::sheet's accents (analyses the sound)
  std::vector<speechmap::PhoneInterval> confirming_phones;  // fitted keys: a closure at each /m b p/
  Notes notes;
  Progress progress;
};

struct Sync {
  speechmap::FrameTracks tracks;
  speechmap::TrackSet keys;                     // the tension keys the tracks were sampled from
  speechmap::ExposureSheet sheet;               // one row per frame
  std::vector<speechmap::PhoneInterval> phones; // phonetic syncs
  std::vector<recognition::WordInterval> words; // syncs from a transcript
};

// The sound's frames at `fps` (common/frames.h): how many frames every output of it has.
int soundFrames(const audio::Audio& sound, double fps);

// The transcript aligned to the sound (resampled to the recogniser's 16 kHz first); words
// whose pronunciation was guessed are named in a note. Throws as recognition::Aligner.
recognition::Alignment alignTranscript(const audio::Audio& sound, const std::string& transcript,
                                       const Notes& notes = {});

Sync syncFromTranscript(const audio::Audio& sound, const std::string& transcript, const SyncOptions& options);
// Throws "origin: problem" for phones past the end of the sound or unknown to the table.
Sync syncFromPhones(const audio::Audio& sound, const std::vector<speechmap::PhoneInterval>& phones,
                    const SyncOptions& options, const std::string& origin);
// Keys traced at another frame rate than options.fps are retimed (their times kept); the
// closures of the keys (the speaker's closed level, speechmap::closuresOf) are sealed, and
// so is every /m b p/ of options.confirming_phones. Keys past the sound's last frame throw
// "origin: keys[i] at frame F is past ...".
Sync syncFromFit(const audio::Audio& sound, const std::vector<speechmap::FittedKey>& keys,
                 const SyncOptions& options, const std::string& origin);
// Traced keys fitted to the default rig (as `phonoscope fit` does), then syncFromFit.
Sync syncFromKeys(const audio::Audio& sound, const keys::KeySet& keys, const SyncOptions& options,
                  const std::string& origin);
// No transcript: the phones PocketSphinx hears (its phone loop), or the words it hears
// aligned, synced as a transcript's would be.
enum class Recognizer { Phones, Words };
Sync syncFromRecognition(const audio::Audio& sound, Recognizer recognizer, const SyncOptions& options);
// The sound alone: the jaw follows the sound's opening (no lips, no closures).
Sync syncFromAudio(const audio::Audio& sound, const SyncOptions& options);

// The fit's keys as the speech map keys them.
std::vector<speechmap::FittedKey> fittedKeys(const fitting::FitResult& fit);

// ---- Render: tracks -> clip -------------------------------------------------------------

struct RenderRequest {
  render::ClipOptions clip;          // fps and frame_count: set by renderTracks when 0
  face::PoseOptions pose;
  face::Identity identity;           // whose face (face/identity.h); seed 0: the default face
  render::Variation variation;       // light, camera, head motion, blinks; seed 0: none
  std::shared_ptr<const face::Character> character;  // a rigged head in place of the identity's
                                                     // face (the identity's palette tints it)
};

// Renders `tracks` on the identity's face (or request.character) to `path` (a video file, or a folder of PNGs):
// at clip.fps (default the tracks' rate) over the sound's frames when clip.audio is set
// (its duration decided by audio::readSoundTrack, as the syncs decide it), else the
// tracks' duration. Poses are interpolated in time; a held pose is posed once. With a
// variation, source frame i is seen with its camera and light, the head moved by
// render::headMotionAt(i / fps) and the lids closed by its blinks (the larger of the
// tracks' blink and the variation's). The eyes look at the camera in every frame
// (render::gazeTarget: request.pose.focus is set per frame).
void renderTracks(const speechmap::FrameTracks& tracks, RenderRequest request, const std::string& path);

// Throws "origin: frame N: problem" for a track that is not a parameter of the rig.
void requireRigParameters(const speechmap::FrameTracks& tracks, const face::Rig& rig, const std::string& origin);

// Builds the default face and brings up GL once (shaders compiled, the driver loaded), so
// that a render later in the process finds them ready. For another core meanwhile.
void warmUpRenderer();

// ---- Run: the whole pipeline -------------------------------------------------------------

struct RunRequest {
  std::string audio;       // the sound track (or the video, whose sound is used)
  std::string video;       // video of the actor: traced, fitted (muscle-fitted sync)...
  std::string transcript;  // ... or what is said (phonetic sync)
  SyncOptions sync;
  RenderRequest render;    // render.clip.audio: set to `audio` unless silent
  Progress trace_progress, render_progress;
};

struct StageTime {
  std::string name;
  double seconds = 0;
};

struct RunResult {
  Sync sync;
  double sound_s = 0;
  std::vector<StageTime> stages;  // trace, sync, render (the last two from a transcript)
};

// trace, fit, sync, render (from video) or align, sync, render (from a transcript); the
// face and GL are brought up on another core while the first stage runs.
RunResult runPipeline(const RunRequest& request, const std::string& path);

// ---- Learn: footage -> a viseme table (speechmap/learn.h) -----------------------------

// One clip to learn from: a video of the actor (traced on every frame) or keys traced
// before, and what is said: a transcript (aligned to the sound) or phone timings. The
// sound is the video's, or `audio`.
struct LearningSource {
  std::string name;  // for messages and the table's "about"
  std::string video, audio, keys, transcript, phonemes;
};

// The clip's mouth on every frame (traced, fitted), its phones and its sound's opening.
// Throws "name: problem" for a source with neither video nor keys, or with no phones.
speechmap::LearningClip learningClip(const LearningSource& source, const Notes& notes = {});

}  // namespace phonoscope::pipeline
