// phonoscope analyse: the accents, pauses and voiced stretches of a sound track (thesis
// 5.3.1), as JSON or TSV, and optionally the audio exposure sheet (one row per frame).
#include "audio/audio.h"
#include "cli/command.h"
#include "cli/input.h"
#include "cli/output.h"
#include "cli/progress.h"

#include <optional>

namespace phonoscope::cli {
namespace {

struct AnalyseArgs {
  std::string audio;
  double fps = 25;
  std::string output = "-";
  std::string format;  // json | tsv; empty: from the output's extension, else json
  std::string sheet;
  std::optional<double> raw_rate_hz;  // set: headerless PCM at this rate
};

std::string chosenFormat(const AnalyseArgs& args) {
  if (!args.format.empty()) return args.format;
  const std::string& o = args.output;
  return o.size() > 4 && o.compare(o.size() - 4, 4, ".tsv") == 0 ? "tsv" : "json";
}

int run(AnalyseArgs args) {
  if (!(args.fps > 0 && args.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  const std::string format = chosenFormat(args);
  args.output = outputTarget(args.output, defaultStem(args.audio) + "." + format);
  if (args.raw_rate_hz && !(*args.raw_rate_hz >= 1000 && *args.raw_rate_hz <= 1e6))
    throw UsageError("--raw-rate must be in 1000..1000000 Hz");
  if (!args.sheet.empty() && args.sheet == args.output) throw UsageError("--sheet and -o name the same file");
  Output output(args.output);
  std::optional<Output> sheet;
  if (!args.sheet.empty()) sheet.emplace(args.sheet);
  args.audio = inputPath(args.audio);

  Progress progress("analyse");
  audio::ReadOptions read;
  read.raw_rate_hz = args.raw_rate_hz.value_or(0);
  const audio::Audio sound = args.raw_rate_hz ? audio::readAudio(args.audio, read) : audio::readSoundTrack(args.audio);
  progress.update(0.3);
  const audio::Analysis analysis = audio::analyse(sound, args.fps);
  progress.update(0.9);
  output.write(format == "tsv" ? audio::analysisTsv(analysis) : audio::analysisJson(analysis));
  if (sheet) sheet->write(audio::exposureSheet(analysis));
  output.commit();
  if (sheet) sheet->commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<AnalyseArgs>();
  app.add_option("audio", args->audio, "Sound file (WAV, FLAC, OGG, AIFF, ... or raw PCM; '-': standard input)")
      ->required();
  app.add_option("--fps", args->fps, "Project frame rate (24 film, 25 video, 30)")->capture_default_str();
  app.add_option("-o,--output", args->output,
                 "Analysis file ('-': standard output; DIR/: DIR/AUDIO's name.json or .tsv)")->capture_default_str();
  app.add_option("--format", args->format, "json or tsv (default: from -o's extension, else json)")
      ->check(CLI::IsMember({"json", "tsv"}));
  app.add_option("--sheet", args->sheet, "Also write the exposure sheet (TSV, one row per frame)");
  app.add_option("--raw-rate", args->raw_rate_hz,
                 "Read AUDIO as headerless 16-bit little-endian mono PCM at this rate (Hz)");
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("analyse", "Find accents, pauses and voicing in a sound track", setup);

}  // namespace phonoscope::cli
