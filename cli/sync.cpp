// phonoscope sync: the per-frame tension tracks of the face for a sound track (SPEC 6),
// from phoneme timings (a transcript aligned with PocketSphinx, or a timing file), from
// muscle-fitted keys, or, with neither, from the sound's opening alone (pipeline/).
#include "cli/command.h"
#include "cli/input.h"
#include "cli/inputs.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "common/frames.h"
#include "common/text.h"
#include "pipeline/pipeline.h"

#include <cmath>
#include <filesystem>
#include <optional>

namespace phonoscope::cli {
namespace {

namespace sm = speechmap;

struct SyncArgs {
  std::string audio, output;
  std::string fit, keys, transcript, phonemes;  // at most one: the source of the keys
  std::optional<double> fps;                     // default 25, or the fit's frame rate
  std::string visemes, tier, sheet, phases;
  std::string av_offset = "report";              // report | auto | a whole number of frames
  std::string recognizer = "phones";             // no source: phones | words | none
  // Overrides of the table's timing (speechmap::VisemeTiming), when given.
  std::optional<double> lead_frames, articulation;
  std::optional<int> min_closed_frames;
  bool coarticulation = false;
  std::optional<double> raw_rate_hz;
};

// A shift of the keys by --av-offset N frames (0 for report and auto).
int avShiftFrames(const std::string& text) {
  if (text == "report" || text == "auto") return 0;
  try {
    return int(common::parseWhole(text, "--av-offset", -common::kMaxFrames, common::kMaxFrames));
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string(e.what()) + " (or report, auto)");
  }
}

void checkArgs(const SyncArgs& args) {
  if (!args.fit.empty() && !args.keys.empty()) throw UsageError("give --fit or --keys, not both");
  if (!args.transcript.empty() && !args.phonemes.empty()) throw UsageError("give --transcript or --phonemes, not both");
  if (args.fps && !(*args.fps > 0 && *args.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  if (args.articulation && !(*args.articulation >= 0 && *args.articulation <= 2))
    throw UsageError("--articulation must be in 0..2");
  if (args.lead_frames && !(std::fabs(*args.lead_frames) <= 10)) throw UsageError("--lead must be within -10..10 frames");
  if (args.min_closed_frames && (*args.min_closed_frames < 1 || *args.min_closed_frames > 25))
    throw UsageError("--min-closed must be 1..25 frames");
  avShiftFrames(args.av_offset);
  if (args.raw_rate_hz && !(*args.raw_rate_hz >= 1000 && *args.raw_rate_hz <= 1e6))
    throw UsageError("--raw-rate must be in 1000..1000000 Hz");
  const std::vector<std::string> outputs{args.output, args.sheet, args.phases};
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (!outputs[i].empty() && outputs[i] == outputs[j]) throw UsageError("two outputs name " + outputs[i]);
}

pipeline::SyncOptions syncOptions(const SyncArgs& args, const sm::VisemeTable& table) {
  pipeline::SyncOptions o;
  o.fps = args.fps;
  if (args.lead_frames || args.articulation || args.min_closed_frames || args.coarticulation) {
    sm::PhoneticOptions p = sm::timedOptions(table.timing, args.fps.value_or(25.0));
    if (args.lead_frames) p.lead_frames = *args.lead_frames;
    if (args.articulation) p.articulation = *args.articulation;
    if (args.min_closed_frames) p.min_closed_frames = *args.min_closed_frames;
    if (args.coarticulation) p.coarticulation = true;
    o.phonetic = p;
  }
  o.visemes = &table;
  o.av_offset = args.av_offset == "report" ? pipeline::SyncOptions::AvOffset::Report
                : args.av_offset == "auto" ? pipeline::SyncOptions::AvOffset::Correct
                                           : pipeline::SyncOptions::AvOffset::Shift;
  o.av_shift_frames = avShiftFrames(args.av_offset);
  o.exposure_sheet = !args.sheet.empty();
  o.notes = [](const std::string& text) { note("sync", text); };
  return o;
}

// The phones of the transcript (read before the work) or the timing file, when one is given.
std::vector<sm::PhoneInterval> givenPhones(const SyncArgs& args, const std::string& transcript,
                                           const audio::Audio& sound, const pipeline::SyncOptions& options) {
  if (!transcript.empty()) return pipeline::alignTranscript(sound, transcript, options.notes).phones;
  if (!args.phonemes.empty()) return sm::readPhoneFile(args.phonemes, args.tier, options.fps.value_or(25));
  return {};
}

pipeline::Sync makeSync(const SyncArgs& args, const std::string& transcript, const audio::Audio& sound,
                        pipeline::SyncOptions options) {
  const bool fitted = !args.keys.empty() || !args.fit.empty();
  if (fitted) {
    options.confirming_phones = givenPhones(args, transcript, sound, options);  // they confirm the closures
    return args.keys.empty() ? pipeline::syncFromFit(sound, sm::readFittedKeys(args.fit), options, args.fit)
                             : pipeline::syncFromKeys(sound, keys::readKeysFile(args.keys), options, args.keys);
  }
  if (!transcript.empty()) return pipeline::syncFromTranscript(sound, transcript, options);
  if (!args.phonemes.empty())
    return pipeline::syncFromPhones(sound, sm::readPhoneFile(args.phonemes, args.tier, options.fps.value_or(25)), options,
                                    args.phonemes);
  if (args.recognizer == "none") return pipeline::syncFromAudio(sound, options);
  return pipeline::syncFromRecognition(
      sound, args.recognizer == "words" ? pipeline::Recognizer::Words : pipeline::Recognizer::Phones, options);
}

// Every input argument that is "-" made the path of standard input's copy.
void readInputs(SyncArgs& args) {
  for (std::string* input : {&args.audio, &args.fit, &args.keys, &args.phonemes, &args.visemes})
    if (!input->empty()) *input = inputPath(*input);
  if (args.transcript == "-") args.transcript = inputPath(args.transcript);
}

int run(SyncArgs args) {
  args.output = outputTarget(args.output, defaultStem(args.audio) + ".tracks.json");
  checkArgs(args);
  const std::string soundFile =
      isStandardStream(args.audio) ? "" : std::filesystem::absolute(args.audio).lexically_normal().string();
  readInputs(args);
  common::requireReadableFile(args.audio, "audio");
  const std::string transcript = args.transcript.empty() ? "" : transcriptArgument(args.transcript);
  if (!args.phonemes.empty()) common::requireReadableFile(args.phonemes, "phoneme file");
  if (!args.fit.empty()) common::requireReadableFile(args.fit, "fit");
  if (!args.keys.empty()) common::requireReadableFile(args.keys, "keys");
  if (!args.visemes.empty()) common::requireReadableFile(args.visemes, "viseme table");
  const sm::VisemeTable table = args.visemes.empty() ? sm::defaultVisemeTable() : sm::readVisemeTable(args.visemes);
  Output output(args.output);
  std::optional<Output> sheet, phases;
  if (!args.sheet.empty()) sheet.emplace(args.sheet);
  if (!args.phases.empty()) phases.emplace(args.phases);

  Progress progress("sync");
  audio::ReadOptions read;
  read.raw_rate_hz = args.raw_rate_hz.value_or(0);
  const audio::Audio sound = args.raw_rate_hz ? audio::readAudio(args.audio, read) : audio::readSoundTrack(args.audio);
  progress.update(0.1);
  pipeline::SyncOptions options = syncOptions(args, table);
  options.progress = [&progress](double f) { progress.update(0.1 + 0.85 * f); };
  pipeline::Sync sync = makeSync(args, transcript, sound, options);
  sync.tracks.sound_file = soundFile;

  output.write(sm::formatFrameTracks(sync.tracks));
  if (sheet) sheet->write(sm::exposureSheetTsv(sync.sheet));
  if (phases) {
    sm::PhaseSet set;
    for (const auto& [name, track] : sync.keys) set[name] = sm::phasesFromTrack(track);
    phases->write(sm::formatPhases(set));
  }
  output.commit();
  if (sheet) sheet->commit();
  if (phases) phases->commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<SyncArgs>();
  app.add_option("audio", args->audio, "Sound track (WAV, FLAC, OGG, AIFF, ... or raw PCM; '-': standard input)")
      ->required();
  app.add_option("-o,--output", args->output,
                 "Tracks file to write (JSON, one value per frame; '-': standard output; DIR/: DIR/AUDIO.tracks.json)")
      ->required();
  auto* fit = app.add_option("--fit", args->fit, "Muscle-fitted keys (the fit's JSON)");
  auto* keys = app.add_option("--keys", args->keys, "Traced mouth keys, fitted here to the muscle model");
  auto* transcript = app.add_option("--transcript", args->transcript,
                                    "What is said: a text file, or the text itself (aligned with PocketSphinx); "
                                    "with --keys or --fit, its /m b p/ confirm the closures");
  auto* phonemes = app.add_option("--phonemes", args->phonemes,
                                  "Phone timings: TSV (start end phone), Praat TextGrid, or mouth cues: Rhubarb "
                                  "TSV/JSON/XML, Moho switch data (at --fps), Papagayo .pgo; with --keys or --fit, "
                                  "its /m b p/ confirm the closures");
  fit->excludes(keys);
  transcript->excludes(phonemes);
  app.add_option("--recognizer", args->recognizer,
                 "With no keys, transcript or phones: what PocketSphinx recognises, 'phones' or 'words'; "
                 "'none' for the jaw following the sound alone")
      ->check(CLI::IsMember({"phones", "words", "none"}))
      ->capture_default_str();
  app.add_option("--fps", args->fps, "Frame rate of the tracks (default 25, or the fit's)");
  app.add_option("--visemes", args->visemes, "Phone -> viseme -> tension table replacing the built-in one");
  app.add_option("--tier", args->tier,
                 "TextGrid tier holding the phones (default: phones/phone/...), or the Papagayo voice (default: the first)");
  app.add_option("--lead", args->lead_frames, "Frames by which mouth shapes lead the sound (default: the table's)");
  app.add_option("--min-closed", args->min_closed_frames,
                 "Frames a closed mouth (m b p) is held at least (default: the table's)");
  app.add_option("--articulation", args->articulation,
                 "Scale of every shape toward rest, 0..2 (default: the table's; off the sound's emphasis)");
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

}  // namespace phonoscope::cli
