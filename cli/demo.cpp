// phonoscope demo: Phonoscope on its own sample (pipeline/demo.h): the face model's vowels
// and expressions, and the whole pipeline on a dialogue espeak-ng speaks.
#include "cli/command.h"
#include "cli/progress.h"
#include "common/atomic_output.h"
#include "pipeline/demo.h"

#include <iostream>
#include <memory>

namespace phonoscope::cli {
namespace {

Runner setup(CLI::App& app) {
  auto out = std::make_shared<std::string>("demo-out/");
  app.add_option("-o,--output", *out, "Output folder (created; ends in /)");
  return [out]() {
    std::string folder = *out;
    if (folder == "-") throw UsageError("-o -: the demo writes a folder; name one");
    if (folder.back() != '/') folder += '/';
    common::AtomicOutput output(folder, commonOptions().force);
    std::string part;  // the part the bar shows
    std::unique_ptr<Progress> bar;
    pipeline::writeDemo(
        output.temporary(),
        [&](const std::string& now, double fraction) {
          if (now != part) bar.reset(), bar = std::make_unique<Progress>(now), part = now;
          bar->update(fraction);
        },
        [](const std::string& text) { note("demo", text); });
    bar.reset();
    output.commit();
    if (!commonOptions().quiet)
      std::cerr << "demo: wrote the poses, demo.mp4 and the dialogue's syncs, comparison and dialogue.mp4 to "
                << folder << "\n";
    return 0;
  };
}

}  // namespace

PHONOSCOPE_COMMAND("demo", "The vowels and expressions of the default face, and the pipeline on a spoken dialogue",
                   setup);

}  // namespace phonoscope::cli
