// `phonoscope demo`: Phonoscope on its own sample, with nothing but the installed packages.
//
// The face model: Fromkin's five vowels (SPEC 8) and the six expressions (thesis 4.6), each
// as a mesh and a rendered still with its measures, and a clip easing from rest through
// every pose.
//
// The pipeline: espeak-ng speaks a line; the "actor" is a coarticulated mouth on the
// aligned phones (Cohen & Massaro blending, a little under-articulated, as real mouths
// are), seen by a frontal camera on every frame as traced keys would see it. Keys at the
// accents are fitted (muscle-fitted sync), the transcript is aligned (phonetic sync), both
// are compared with the actor on every frame and the fitted sync is rendered with the sound.
#pragma once

#include "pipeline/pipeline.h"

#include <filesystem>

namespace phonoscope::pipeline {

extern const char* const kDemoDialogue;

// Writes into `folder` (which exists): the poses' .obj and .png, measures.json, demo.mp4;
// dialogue.wav, dialogue.txt, actor.keys.json (every frame), accents.keys.json (the keys
// the fit sees), fitted.json, phonetic.json, comparison.json, comparison.png and
// dialogue.mp4. `progress` is told each part's name and fraction. Throws "what: problem".
using PartProgress = std::function<void(const std::string& part, double fraction)>;
void writeDemo(const std::filesystem::path& folder, const PartProgress& progress, const Notes& notes);

}  // namespace phonoscope::pipeline
