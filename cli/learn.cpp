// phonoscope learn: a viseme table learned from footage (speechmap/learn.h): each clip of a
// manifest traced, fitted and aligned (pipeline::learningClip), the classes' shapes, the
// timing and the emphasis learned, and the table written for `sync --visemes`. --report
// scores it clip by clip, each left out of the learning in turn.
#include "cli/command.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "common/csv.h"
#include "common/text.h"
#include "pipeline/pipeline.h"

#include <cstdio>
#include <filesystem>

namespace phonoscope::cli {
namespace {

namespace fs = std::filesystem;
namespace sm = speechmap;

struct LearnArgs {
  std::string manifest, output, base;
  bool report = false;
};

const std::vector<std::string>& columns() {
  static const std::vector<std::string> names{"name", "video", "audio", "keys", "transcript", "phonemes"};
  return names;
}

// A manifest field as a path relative to the manifest's folder (empty stays empty).
std::string resolved(const fs::path& folder, const std::string& value) {
  return value.empty() ? value : (fs::path(value).is_absolute() ? fs::path(value) : folder / value).string();
}

pipeline::LearningSource sourceOf(const std::vector<std::string>& header, const common::CsvRecord& record,
                                  const std::string& manifest) {
  const std::string where = manifest + ":" + std::to_string(record.line);
  if (record.fields.size() != header.size())
    throw std::runtime_error(where + ": " + std::to_string(record.fields.size()) + " fields, the header has " +
                             std::to_string(header.size()));
  std::map<std::string, std::string> f;
  for (std::size_t c = 0; c < header.size(); ++c) f[header[c]] = record.fields[c];
  const fs::path folder = fs::absolute(manifest).parent_path();
  pipeline::LearningSource s;
  s.name = f["name"].empty() ? fs::path(f["video"].empty() ? f["keys"] : f["video"]).stem().string() : f["name"];
  s.video = resolved(folder, f["video"]), s.audio = resolved(folder, f["audio"]), s.keys = resolved(folder, f["keys"]);
  s.phonemes = resolved(folder, f["phonemes"]);
  s.transcript = f["transcript"].empty() ? "" : common::textOrFile(resolved(folder, f["transcript"]).size() &&
                                                                           common::looksLikeFileName(f["transcript"])
                                                                       ? resolved(folder, f["transcript"])
                                                                       : f["transcript"]);
  for (const std::string* file : {&s.video, &s.audio, &s.keys, &s.phonemes})
    if (!file->empty()) common::requireReadableFile(*file, "file");
  return s;
}

std::vector<pipeline::LearningSource> readSources(const std::string& manifest) {
  const std::vector<common::CsvRecord> records =
      common::csvRecords(common::readTextFile(manifest, "manifest"), manifest);
  if (records.empty()) throw std::runtime_error(manifest + ": no header line");
  std::vector<std::string> header;
  for (const std::string& h : records[0].fields) {
    if (std::find(columns().begin(), columns().end(), h) == columns().end())
      throw std::runtime_error(manifest + ": unknown column '" + h + "' (columns: name, video, audio, keys, transcript, phonemes)");
    header.push_back(h);
  }
  std::vector<pipeline::LearningSource> out;
  for (std::size_t r = 1; r < records.size(); ++r) out.push_back(sourceOf(header, records[r], manifest));
  if (out.empty()) throw std::runtime_error(manifest + ": no clips");
  return out;
}

// Each clip scored with the base table and with the table learned from the others.
void report(const std::vector<sm::LearningClip>& clips, const sm::VisemeTable& base, const face::MouthModel& model) {
  std::printf("%-16s %9s %9s %9s %9s\n", "clip", "base r", "learned r", "base oa", "learned oa");
  for (std::size_t k = 0; k < clips.size(); ++k) {
    std::vector<sm::LearningClip> others;
    for (std::size_t j = 0; j < clips.size(); ++j)
      if (j != k) others.push_back(clips[j]);
    const sm::LearningScore b = sm::scoreTable(clips[k], base, model);
    const sm::LearningScore l =
        others.empty() ? b : sm::scoreTable(clips[k], sm::learnVisemeTable(others, base, model), model);
    std::printf("%-16s %9.3f %9.3f %9.2f %9.2f\n", clips[k].name.c_str(), b.opening_r, l.opening_r,
                b.over_articulation, l.over_articulation);
  }
}

int run(const LearnArgs& a) {
  common::requireReadableFile(a.manifest, "manifest");
  Output output(a.output);
  const sm::VisemeTable base = a.base.empty() ? sm::defaultVisemeTable() : sm::readVisemeTable(a.base);
  const std::vector<pipeline::LearningSource> sources = readSources(a.manifest);
  std::vector<sm::LearningClip> clips;
  Progress progress("learn");
  for (const pipeline::LearningSource& s : sources) {
    clips.push_back(pipeline::learningClip(s, [](const std::string& text) { note("learn", text); }));
    progress.update(0.8 * clips.size() / sources.size());
  }
  const face::MouthModel model(face::defaultRig());
  const sm::VisemeTable table = sm::learnVisemeTable(clips, base, model);
  if (a.report) report(clips, base, model);
  output.write(sm::formatVisemeTable(table));
  output.commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<LearnArgs>();
  app.add_option("manifest", a->manifest,
                 "Clips to learn from: CSV with a header of name, video, audio, keys, transcript, phonemes "
                 "(a video or keys, and a transcript or phone timings, per row; paths relative to the manifest)")
      ->required();
  app.add_option("-o,--output", a->output, "The learned viseme table (JSON, for sync --visemes; '-': standard output)")
      ->required();
  app.add_option("--base", a->base, "The table to learn on top of (default: the built-in one)");
  app.add_flag("--report", a->report, "Score each clip with the base table and the table learned without it");
  return [a]() { return run(*a); };
}

}  // namespace

PHONOSCOPE_COMMAND("learn", "Learn a viseme table (shapes, timing, emphasis) from footage of an actor", setup);

}  // namespace phonoscope::cli
