// The comparison video (SPEC 7): the actor's video next to each sync rendered on the face
// model, frame for frame, with the sound, so a researcher sees where the syncs part.
#pragma once

#include "compare/reference.h"
#include "face/character.h"
#include "render/render.h"
#include "speechmap/tracks.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phonoscope::compare {

struct SideBySideOptions {
  std::string source;                  // the actor's video (any format ffmpeg reads)
  std::string audio;                   // sound to mux; empty: the source's own
  render::View view = render::View::Front;
  int panel_height = 360;              // pixels; each panel is as wide as the source's aspect
  std::optional<PixelBox> source_crop;  // the part of the source frame shown (pixels;
                                        // e.g. the actor's mouth for the mouth view)
  std::function<void(double)> progress;
  std::shared_ptr<const face::Character> character;  // the face the syncs speak on (none: the default face)
};

// Writes `path` (a video file, or a folder of PNGs ending in '/'): the source, then one
// panel per tracks file, labelled with `names`. The tracks' frame rate is the clip's; the
// source frame shown is the one at the same time (cropped when asked: the panels then take
// the crop's aspect). Throws "file: problem".
void writeSideBySide(const std::vector<speechmap::FrameTracks>& syncs, const std::vector<std::string>& names,
                     const SideBySideOptions& options, const std::string& path);

}  // namespace phonoscope::compare
