// phonoscope compare: scores syncs against the actor's traced mouth (SPEC 7, compare/):
// each tracks file is measured through the face model and compared with the reference
// keys carried into model space: errors, correlation, lag, closures and
// over-articulation, as a table, a JSON report, a plot of the openings and a video of the
// actor beside each sync.
#include "cli/command.h"
#include "cli/input.h"
#include "cli/inputs.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "common/text.h"
#include "compare/plot.h"
#include "compare/reference.h"
#include "compare/report.h"
#include "compare/side_by_side.h"
#include "pipeline/pipeline.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace phonoscope::cli {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string reference, phonemes, transcript, audio, report, plot, video, source, view = "front", character;
  std::vector<std::string> tracks, names;
};

// The phones for the closure hits: the timing file's (Moho switches at `fps`), or the
// transcript (read before the work) aligned to the sound.
std::vector<speechmap::PhoneInterval> phonesOf(const CompareArgs& a, const std::string& transcript,
                                               const std::optional<audio::Audio>& sound, double fps) {
  if (!a.phonemes.empty()) return speechmap::readPhoneFile(a.phonemes, "", fps);
  if (transcript.empty()) return {};
  return pipeline::alignTranscript(*sound, transcript).phones;
}

// How the report names a file: relative to the report's own folder, so that the two can
// move together (as given when the report goes to standard output).
std::string reportName(const CompareArgs& a, const std::string& file) {
  if (a.report.empty() || a.report == "-") return file;
  const fs::path folder = fs::absolute(a.report).parent_path();
  return fs::absolute(file).lexically_proximate(folder).string();
}

// A candidate's tracks: a tracks file as it is; a file of mouth cues or phone timings
// (Rhubarb TSV/JSON/XML, Moho, Papagayo, TSV, TextGrid) synced into phonetic tracks over
// the reference's frames, as `sync --phonemes` does by default (shapes to tensions through
// the viseme table). `cues` tells which it was.
speechmap::FrameTracks candidateTracks(const std::string& path, const compare::MouthSeries& reference, bool& cues) {
  namespace sm = speechmap;
  const std::string text = common::readTextFile(path, "tracks file");
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  cues = first == std::string::npos || text[first] != '{' || text.find("\"mouthCues\"") != std::string::npos;
  if (!cues) return sm::parseFrameTracks(text, path);
  const double fps = reference.fps;
  const int frames = int(reference.opening_mm.size());
  const std::vector<sm::PhoneInterval> phones = sm::readPhoneFile(path, "", fps);
  sm::FrameTracks tracks;
  try {
    tracks = sm::sampleTracks(sm::phoneticTracks(phones, sm::defaultVisemeTable(), fps, frames), fps, frames,
                              "phonetic");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  tracks.visemes = sm::frameVisemes(phones, sm::defaultVisemeTable(), fps, frames);
  return tracks;
}

std::vector<compare::Candidate> candidates(const CompareArgs& a, const compare::MouthSeries& reference) {
  std::vector<compare::Candidate> out;
  for (std::size_t k = 0; k < a.tracks.size(); ++k) {
    bool cues = false;
    speechmap::FrameTracks tracks = candidateTracks(inputPath(a.tracks[k]), reference, cues);
    const std::string name = !a.names.empty() ? a.names[k]
                             : cues || tracks.method.empty() ? a.tracks[k] : tracks.method;
    out.push_back({name, isStandardStream(a.tracks[k]) ? "-" : reportName(a, a.tracks[k]), std::move(tracks)});
  }
  return out;
}

// The outputs' targets (DIR/ gets the default names), none named twice.
void checkOutputs(CompareArgs& a) {
  a.report = a.report.empty() ? a.report : outputTarget(a.report, "comparison.json");
  a.plot = a.plot.empty() ? a.plot : outputTarget(a.plot, "comparison.png");
  a.video = a.video.empty() ? a.video : outputTarget(a.video, "comparison.mp4");
  if ((!a.report.empty() && (a.report == a.plot || a.report == a.video)) || (!a.plot.empty() && a.plot == a.video))
    throw UsageError("-o, --plot and --video must name different files");
}

render::View checkArgs(const CompareArgs& a) {
  if (!a.names.empty() && a.names.size() != a.tracks.size())
    throw UsageError("--names: " + std::to_string(a.names.size()) + " names for " + std::to_string(a.tracks.size()) +
                     " tracks files");
  if (!a.transcript.empty() && a.audio.empty()) throw UsageError("--transcript needs --audio");
  if (a.video.empty() != a.source.empty()) throw UsageError("--video and --source go together");
  if (!a.character.empty() && a.video.empty()) throw UsageError("--character applies to --video");
  render::View view;
  try {
    view = render::parseView(a.view);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (view == render::View::Split) throw UsageError("--view: split does not fit a side-by-side panel");
  for (const std::string& name : a.names) requireUtf8Argument(name, "--names");
  for (const std::string& file : a.tracks) requireUtf8Argument(file, "the name of " + file);
  requireUtf8Argument(a.reference, "the name of " + a.reference);  // the report names them
  return view;
}

void writeVideo(const CompareArgs& a, const compare::Comparison& c, const keys::KeySet& reference, render::View view,
                const std::shared_ptr<const face::Character>& character, const std::string& path) {
  compare::SideBySideOptions options;
  options.source = a.source;
  options.audio = a.audio;
  options.view = view;
  options.character = character;
  if (view == render::View::Mouth) options.source_crop = compare::mouthCrop(reference);
  Progress progress("side by side");
  options.progress = [&](double f) { progress.update(f); };
  std::vector<speechmap::FrameTracks> syncs;
  std::vector<std::string> names;
  for (const compare::Candidate& candidate : c.candidates) syncs.push_back(candidate.tracks), names.push_back(candidate.name);
  compare::writeSideBySide(syncs, names, options, path);
}

// Every input argument that is "-" made the path of standard input's copy (the tracks are
// read in candidates()).
void readInputs(CompareArgs& a) {
  const bool ownSound = a.source == a.audio;  // --audio clip.mpg --source clip.mpg
  std::vector<std::string> inputs = a.tracks;
  inputs.insert(inputs.end(), {a.reference, a.phonemes, a.audio, ownSound ? "" : a.source, a.transcript, a.character});
  requireOneStandardInput(inputs);
  for (std::string* input : {&a.reference, &a.phonemes, &a.audio, &a.source, &a.character})
    if (!input->empty() && !(input == &a.source && ownSound)) *input = inputPath(*input);
  if (ownSound) a.source = a.audio;
  if (a.transcript == "-") a.transcript = inputPath(a.transcript);
}

int run(CompareArgs a) {
  const render::View view = checkArgs(a);
  checkOutputs(a);
  // Existing outputs are refused before the work; all are written, then committed.
  std::optional<Output> report, plot, video;
  if (!a.report.empty()) report.emplace(a.report);
  if (!a.plot.empty()) plot.emplace(a.plot, "comparison.png");
  if (!a.video.empty()) video.emplace(a.video, "comparison.mp4");
  const std::string referenceName = isStandardStream(a.reference) ? "-" : reportName(a, a.reference);
  readInputs(a);
  if (!a.source.empty()) common::requireReadableFile(a.source, "video");
  common::requireReadableFile(a.reference, "keys file");
  for (const std::string& file : a.tracks) common::requireReadableFile(file, "tracks file");
  if (!a.audio.empty()) common::requireReadableFile(a.audio, "audio");
  if (!a.phonemes.empty()) common::requireReadableFile(a.phonemes, "phoneme file");
  const std::string transcript = a.transcript.empty() ? "" : transcriptArgument(a.transcript);
  std::shared_ptr<const face::Character> character;
  if (!a.character.empty()) character = std::make_shared<const face::Character>(face::readCharacter(a.character));
  const face::MouthModel model(face::defaultRig());
  const keys::KeySet referenceKeys = keys::readKeysFile(a.reference);
  const compare::MouthSeries reference = compare::referenceSeries(referenceKeys, model, a.reference);
  std::optional<audio::Audio> sound;
  if (!a.audio.empty()) sound = audio::readSoundTrack(a.audio);
  const compare::Comparison comparison = compare::compareSyncs(
      reference, speechmap::bilabialFrames(phonesOf(a, transcript, sound, reference.fps), reference.fps),
      candidates(a, reference), model);
  // The table goes to standard output, unless an output does (then to standard error).
  const bool toStandardOutput = a.report == "-" || a.plot == "-" || a.video == "-";
  std::fputs(compare::scoreTable(comparison).c_str(), toStandardOutput ? stderr : stdout);
  if (plot) {
    std::vector<int> accents;
    if (sound)
      for (const auto& accent : audio::analyse(*sound, reference.fps).accents) accents.push_back(accent.frame);
    std::vector<std::string> names;
    for (const compare::Candidate& c : comparison.candidates) names.push_back(c.name);
    compare::writeOpeningPlot(plot->path(), reference, comparison.series, names, accents);
  }
  if (video) writeVideo(a, comparison, referenceKeys, view, character, video->path());
  if (report) report->write(compare::reportJson(comparison, referenceName).dump(1) + "\n");
  for (auto* out : {&report, &plot, &video})
    if (*out) (*out)->commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  app.add_option("--reference", a->reference, "Traced keys of every frame (the actor's mouth; '-': standard input)")
      ->required();
  app.add_option("tracks", a->tracks,
                 "Syncs to score: tracks files (phonoscope sync), or mouth cues (Rhubarb TSV/JSON/XML, Moho .dat, "
                 "Papagayo .pgo) synced here at the reference's frame rate ('-': standard input)")
      ->required();
  app.add_option("--names", a->names, "Names of the tracks files, in order")->delimiter(',');
  app.add_option("--phonemes", a->phonemes,
                 "Phone timings (TSV, TextGrid, Rhubarb, Papagayo) for closure hits");
  app.add_option("--transcript", a->transcript, "Transcript aligned to --audio for closure hits");
  app.add_option("--audio", a->audio, "The sound track (accents on the plot; alignment of --transcript)");
  app.add_option("-o,--output", a->report, "JSON report ('-': standard output; DIR/: DIR/comparison.json)");
  app.add_option("--plot", a->plot, "PNG plot of the openings over time (DIR/: DIR/comparison.png)");
  app.add_option("--video", a->video,
                 "Side-by-side video: --source next to each sync rendered, with the sound (DIR/: DIR/comparison.mp4)");
  app.add_option("--source", a->source, "The actor's video for --video");
  app.add_option("--character", a->character, "--video: render the syncs on this character of `phonoscope rig`");
  app.add_option("--view", a->view, "View of the rendered panels (front, side, three-quarter, mouth)")
      ->capture_default_str();
  return [a]() { return run(*a); };
}

}  // namespace

PHONOSCOPE_COMMAND("compare", "Score syncs against the traced mouth: errors, r, lag, closures, over-articulation", setup);

}  // namespace phonoscope::cli
