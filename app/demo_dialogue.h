// The dialogue half of `phonoscope demo`: the whole pipeline on a sample the project makes
// itself. espeak-ng speaks a line; the "actor" is a coarticulated mouth on the aligned
// phones (Cohen & Massaro blending, a little under-articulated, as real mouths are), seen
// by a frontal camera on every frame as traced keys would see it. Keys at the accents are
// fitted (muscle-fitted sync), the transcript is aligned (phonetic sync), both are compared
// with the actor on every frame and the fitted sync is rendered with the sound.
#pragma once

#include <filesystem>
#include <string>

namespace phonoscope::app {

extern const char* const kDemoDialogue;

// Writes into `folder`: dialogue.wav, dialogue.txt, actor.keys.json (every frame),
// accents.keys.json (the keys the fit sees), fitted.json, phonetic.json, comparison.json,
// comparison.png and dialogue.mp4. Throws "what: problem" when a stage fails.
void writeDialogueDemo(const std::filesystem::path& folder, bool quiet);

}  // namespace phonoscope::app
