// phonoscope sync: the per-frame tension tracks of the face for a sound track (SPEC 6),
// from phoneme timings (a transcript aligned with PocketSphinx, or a timing file), from
// muscle-fitted keys, or, with neither, from the sound's opening alone.
#include "app/command.h"
#include "app/output.h"
#include "app/progress.h"
#include "audio/audio.h"
#include "face/mouth_model.h"
#include "fitting/fit.h"
#include "speechmap/compare.h"
#include "speechmap/speechmap.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace phonoscope::app {
namespace {

namespace sm = speechmap;

struct SyncArgs {
  std::string audio, output;
  std::string fit, keys, transcript, phonemes;  // at most one: the source of the keys
  std::optional<double> fps;                     // default 25, or the fit's frame rate
  std::string visemes, tier, sheet, phases;
  std::string av_offset = "report";              // report | auto | a whole number of frames
  double lead_frames = 1.0, articulation = 1.0;
  int min_closed_frames = 2;
  bool coarticulation = false;
  std::optional<double> raw_rate_hz;
};

void note(const std::string& text) {
  if (!commonOptions().quiet) std::cerr << "phonoscope: sync: " << text << "\n";
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

void writeAtomically(AtomicOutput& out, const std::string& text) {
  std::ofstream f(out.temporary(), std::ios::binary);
  f << text;
  if (!f.flush()) throw std::runtime_error(out.target().string() + ": cannot write");
}

std::vector<sm::PhoneInterval> alignedPhones(const SyncArgs& args, const audio::Audio& sound,
                                             Progress& progress) {
  const audio::Audio speech = sound.rate_hz == 16000 ? sound : audio::resample(sound, 16000);
  progress.update(0.2);
  sm::Aligner aligner;
  sm::Alignment alignment = aligner.align(speech.samples, speech.rate_hz, textOrFile(args.transcript));
  if (!alignment.guessed_words.empty()) {
    std::string words;
    for (const std::string& w : alignment.guessed_words) words += (words.empty() ? "" : ", ") + w;
    note("not in the dictionary, pronunciation guessed: " + words);
  }
  return alignment.phones;
}

std::vector<sm::PhoneInterval> filePhones(const SyncArgs& args, const sm::VisemeTable& table,
                                          double duration_s, double fps) {
  std::vector<sm::PhoneInterval> phones = sm::readPhoneFile(args.phonemes, args.tier);
  if (!phones.empty() && phones.back().end_s > duration_s + 1.0 / fps)
    throw std::runtime_error(args.phonemes + ": phones run to " + seconds(phones.back().end_s) +
                             ", past the end of the audio (" + seconds(duration_s) + ")");
  std::vector<std::string> labels;
  for (const auto& p : phones) labels.push_back(p.phone);
  std::vector<std::string> unknown = sm::unknownPhones(labels, table);
  if (!unknown.empty()) {
    std::string list;
    for (const std::string& u : unknown) list += (list.empty() ? "'" : ", '") + u + "'";
    throw std::runtime_error(args.phonemes + ": phones not in the viseme table: " + list);
  }
  return phones;
}

const std::string& fitSource(const SyncArgs& args) { return args.fit.empty() ? args.keys : args.fit; }

// Traced keys fitted here with the default rig (as `phonoscope fit` does).
std::vector<sm::FittedKey> fitKeysFile(const std::string& path) {
  face::MouthModel model(face::defaultRig());
  fitting::FitResult result = fitting::fitKeys(fitting::readKeysFile(path), model, {}, path);
  if (result.summary.unconverged > 0)
    note(std::to_string(result.summary.unconverged) + " key(s) did not converge; see phonoscope fit");
  return sm::parseFittedKeys(fitting::fitJsonText(result), path);
}

// Fitted keys: checked against the audio and frame rate, the A/V offset reported and,
// when asked, corrected.
sm::TrackSet fittedKeyTracks(const SyncArgs& args, const std::vector<sm::FittedKey>& keys,
                             const audio::Analysis& analysis, double fps, int frame_count) {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].frame >= frame_count)
      throw std::runtime_error(fitSource(args) + ": keys[" + std::to_string(i) + "] at frame " +
                               std::to_string(keys[i].frame) + " is past the audio's last frame (" +
                               std::to_string(frame_count - 1) + ")");
  int shift = 0;
  const sm::AvOffset offset =
      sm::estimateAvOffset(sm::measureTracks(sm::sampleTracks(sm::fittedTracks(keys), fps, frame_count, ""),
                                             face::MouthModel(face::defaultRig()))
                               .opening_mm,
                           analysis.opening, int(std::lround(0.2 * fps)));
  char text[128];
  std::snprintf(text, sizeof text, "audio-visual offset: video %+d frame(s) against the sound (r = %.2f)",
                offset.lag_frames, offset.correlation);
  note(text);
  if (args.av_offset == "auto") shift = -offset.lag_frames;
  if (args.av_offset != "auto" && args.av_offset != "report") shift = std::stoi(args.av_offset);
  if (shift != 0) note("keys moved by " + std::to_string(shift) + " frame(s)");
  return sm::fittedTracks(keys, shift);
}

void markAccents(sm::ExposureSheet& sheet, const audio::Analysis& analysis) {
  for (const audio::Accent& a : analysis.accents)
    if (a.frame >= 0 && a.frame < int(sheet.rows.size())) sheet.rows[a.frame].accent = a.strength;
}

void checkArgs(const SyncArgs& args) {
  const int sources = !args.fit.empty() + !args.keys.empty() + !args.transcript.empty() + !args.phonemes.empty();
  if (sources > 1) throw UsageError("give one of --fit, --keys, --transcript, --phonemes");
  if (args.fps && !(*args.fps > 0 && *args.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  if (!(args.articulation >= 0 && args.articulation <= 2)) throw UsageError("--articulation must be in 0..2");
  if (!(std::fabs(args.lead_frames) <= 10)) throw UsageError("--lead must be within -10..10 frames");
  if (args.min_closed_frames < 1 || args.min_closed_frames > 25) throw UsageError("--min-closed must be 1..25 frames");
  if (args.av_offset != "report" && args.av_offset != "auto") {
    std::size_t used = 0;
    try {
      std::stoi(args.av_offset, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != args.av_offset.size())
      throw UsageError("--av-offset must be 'report', 'auto' or a whole number of frames");
  }
  const std::vector<std::string> outputs{args.output, args.sheet, args.phases};
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (!outputs[i].empty() && outputs[i] == outputs[j]) throw UsageError("two outputs name " + outputs[i]);
}

int run(const SyncArgs& args) {
  checkArgs(args);
  requireReadableFile(args.audio, "audio");
  if (!args.phonemes.empty()) requireReadableFile(args.phonemes, "phoneme file");
  if (!args.fit.empty()) requireReadableFile(args.fit, "fit");
  if (!args.keys.empty()) requireReadableFile(args.keys, "keys");
  const sm::VisemeTable table = args.visemes.empty() ? sm::defaultVisemeTable() : sm::readVisemeTable(args.visemes);
  std::vector<sm::FittedKey> fitted;
  double fps = args.fps.value_or(25.0);
  if (!args.fit.empty() || !args.keys.empty()) {
    fitted = args.fit.empty() ? fitKeysFile(args.keys) : sm::readFittedKeys(args.fit);
    const double traced = sm::fittedKeysFps(fitted);
    if (traced > 0 && args.fps && std::fabs(traced - *args.fps) > 0.005 * traced)
      throw std::runtime_error(fitSource(args) + ": keys were traced at " + std::to_string(std::lround(traced)) +
                               " fps (frame / time_s) but --fps is " + std::to_string(std::lround(*args.fps)));
    if (traced > 0 && !args.fps) fps = traced;
  }
  // Refuse existing outputs before the work, not after it.
  AtomicOutput output(args.output, commonOptions().force);
  std::unique_ptr<AtomicOutput> sheetOut, phasesOut;
  if (!args.sheet.empty()) sheetOut = std::make_unique<AtomicOutput>(args.sheet, commonOptions().force);
  if (!args.phases.empty()) phasesOut = std::make_unique<AtomicOutput>(args.phases, commonOptions().force);

  Progress progress("sync");
  audio::ReadOptions read;
  read.raw_rate_hz = args.raw_rate_hz.value_or(0);
  const audio::Audio sound = args.raw_rate_hz ? audio::readAudio(args.audio, read) : audio::readSoundTrack(args.audio);
  const int frameCount = audio::frameCount(sound.duration_s(), fps);
  progress.update(0.1);

  sm::PhoneticOptions phonetic;
  phonetic.lead_frames = args.lead_frames;
  phonetic.min_closed_frames = args.min_closed_frames;
  phonetic.articulation = args.articulation;
  phonetic.coarticulation = args.coarticulation;

  sm::TrackSet keys;
  sm::FrameTracks tracks;
  sm::ExposureSheet sheet = sm::blankExposureSheet(fps, frameCount);
  const bool phoneticPath = !args.transcript.empty() || !args.phonemes.empty();
  std::optional<audio::Analysis> analysis;
  if (!phoneticPath || sheetOut) analysis = audio::analyse(sound, fps);
  progress.update(0.3);
  if (phoneticPath) {
    const std::vector<sm::PhoneInterval> phones =
        args.transcript.empty() ? filePhones(args, table, sound.duration_s(), fps)
                                : alignedPhones(args, sound, progress);
    progress.update(0.8);
    keys = sm::phoneticTracks(phones, table, fps, frameCount, phonetic);
    tracks = sm::sampleTracks(keys, fps, frameCount, "phonetic");
    tracks.visemes = sm::frameVisemes(phones, table, fps, frameCount);
    sheet = sm::phoneticExposureSheet(phones, table, fps, frameCount, keys);
  } else if (!fitted.empty()) {
    keys = fittedKeyTracks(args, fitted, *analysis, fps, frameCount);
    tracks = sm::sampleTracks(keys, fps, frameCount, "fitted");
    for (const auto& [name, track] : keys)
      for (const sm::TensionKey& k : track.keys)
        if (k.frame < frameCount) sheet.rows[k.frame].key = true;
  } else {
    sm::AudioJawOptions jaw;
    jaw.jaw_open = table.preset("open").count("jaw") ? table.preset("open").at("jaw") : jaw.jaw_open;
    jaw.articulation = args.articulation;
    jaw.lead_frames = args.lead_frames;
    tracks = sm::FrameTracks{fps, frameCount, "audio", {{"jaw", sm::audioJaw(analysis->opening, jaw)}}, {}};
    for (int f = 0; f < frameCount; ++f) keys["jaw"].add({f, tracks.tracks["jaw"][f], sm::Ease::Linear});
  }
  if (analysis) markAccents(sheet, *analysis);
  progress.update(0.95);

  writeAtomically(output, sm::formatFrameTracks(tracks));
  if (sheetOut) writeAtomically(*sheetOut, sm::exposureSheetTsv(sheet));
  if (phasesOut) {
    sm::PhaseSet phases;
    for (const auto& [name, track] : keys) phases[name] = sm::phasesFromTrack(track);
    writeAtomically(*phasesOut, sm::formatPhases(phases));
  }
  output.commit();
  if (sheetOut) sheetOut->commit();
  if (phasesOut) phasesOut->commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<SyncArgs>();
  app.add_option("audio", args->audio, "Sound track (WAV, FLAC, OGG, AIFF, ... or raw PCM)")->required();
  app.add_option("-o,--output", args->output, "Tracks file to write (JSON, one value per frame)")->required();
  auto* fit = app.add_option("--fit", args->fit, "Muscle-fitted keys (the fit's JSON)");
  auto* keys = app.add_option("--keys", args->keys, "Traced mouth keys, fitted here to the muscle model");
  auto* transcript = app.add_option("--transcript", args->transcript,
                                    "What is said: a text file, or the text itself (aligned with PocketSphinx)");
  auto* phonemes = app.add_option("--phonemes", args->phonemes,
                                  "Phone timings: TSV (start end phone), Praat TextGrid or Rhubarb JSON");
  for (auto* a : {fit, keys, transcript, phonemes})
    for (auto* b : {fit, keys, transcript, phonemes})
      if (a != b) a->excludes(b);
  app.add_option("--fps", args->fps, "Frame rate of the tracks (default 25, or the fit's)");
  app.add_option("--visemes", args->visemes, "Phone -> viseme -> tension table replacing the built-in one");
  app.add_option("--tier", args->tier, "TextGrid tier holding the phones (default: phones/phone/...)");
  app.add_option("--lead", args->lead_frames, "Frames by which mouth shapes lead the sound")->capture_default_str();
  app.add_option("--min-closed", args->min_closed_frames, "Frames a closed mouth (m b p) is held at least")
      ->capture_default_str();
  app.add_option("--articulation", args->articulation, "Scale of every shape toward rest (0..2)")
      ->capture_default_str();
  app.add_flag("--coarticulation", args->coarticulation,
               "Blend shapes with Cohen & Massaro dominance functions instead of plain keys");
  app.add_option("--av-offset", args->av_offset,
                 "Fitted keys: 'report' the audio-visual offset, 'auto' correct it, or move keys N frames")
      ->capture_default_str();
  app.add_option("--sheet", args->sheet, "Also write the exposure sheet (TSV, one row per frame)");
  app.add_option("--phases", args->phases, "Also write the keys as a parameter phase file (thesis 6.3.2)");
  app.add_option("--raw-rate", args->raw_rate_hz, "Read AUDIO as headerless 16-bit mono PCM at this rate (Hz)");
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("sync", "Tension tracks from a sound track and phonemes, a transcript or fitted keys", setup);

}  // namespace phonoscope::app
