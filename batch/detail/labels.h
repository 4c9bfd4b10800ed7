// The labels of a batch clip, for training lip-readers: the words and phones in seconds
// (rounded to the microsecond) with the frames they span, and per output frame the 20
// mouth points of the rendered face in pixels (the 68-point model's 48-67, in its order:
// outer lip from the left corner, then inner lip), projected from the face model through
// the renderer's own camera (render::projectToImage), not detected, and their box.
#pragma once

#include "face/rig.h"
#include "pipeline/pipeline.h"
#include "recognition/align.h"
#include "render/render.h"
#include "speechmap/tracks.h"

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace phonoscope::batch::detail {

// A time in seconds rounded to the microsecond.
double microseconds(double time_s);

// {"words":[{"word","start_s","end_s","frames":[first,last],"guessed"}...],
//  "phones":[{"phone","start_s","end_s","frames":[first,last],"word"}...]}; frames at `fps`
// (common::frameAt), the last the final frame the interval reaches into (at least the first).
nlohmann::json timeLabels(const recognition::Alignment& alignment, double fps);

// [{"frame":j,"mouth":[[x,y] x 20],"box":[x0,y0,x1,y1]}...] for every output frame of
// request.clip (source frame i = floor(j * speed)): the mouth of the request's character or
// identity (its rig; a character's own lips follow its Bezier lips) moved by the
// variation's head motion at i / fps and seen by the front camera of its view with the
// variation's offset (the split view's left panel), as renderTracks draws it; pixels with a
// top-left origin, rounded to 0.01.
nlohmann::json mouthLabels(const speechmap::FrameTracks& tracks, const pipeline::RenderRequest& request);

// A mouth clip's window in one output frame: its top left corner and its size in the
// clip's pixels (sub-pixel, rounded to 0.01; the same size in every frame). A point p of
// the clip is at (p - (x, y)) * crop width / width in the mouth clip.
struct MouthWindow {
  double x = 0, y = 0, width = 0, height = 0;
};

// The windows of a mouth clip, one per output frame of request.clip (`frames` as
// mouthLabels gives them). Each frame's window moves as a point fixed to the head (the rest
// mouth's centre) moves under the variation's head motion, so the mouth stays put in the
// crop while the head moves; the jaw and lips move within it. Its size: 1.8 times the
// widest mouth box (the compare video's mouth view), at least `crop_size`, of its aspect,
// within the frame; centred on the union of the boxes as the head sees them (each less its
// frame's head displacement), clamped inside the frame. Without head motion every frame's
// window is the same.
std::vector<MouthWindow> mouthWindows(const nlohmann::json& frames, const pipeline::RenderRequest& request,
                                      const glm::ivec2& crop_size);

// Writes the mouth clip to `path`: each frame of `clip` (decoded; made with `made_with`)
// resampled from its window (bilinear, image::resampled) to `crop_size`, H.264 as every
// clip, at the clip's rate, with its sound copied if it has one. Throws "the mouth clip
// could not be made: problem" when the clip has fewer frames than windows or ffmpeg fails
// (naming neither file: the paths are temporaries).
void writeMouthClip(const std::string& clip, const render::ClipOptions& made_with, const std::vector<MouthWindow>& windows,
                    const glm::ivec2& crop_size, const std::string& path);

}  // namespace phonoscope::batch::detail
