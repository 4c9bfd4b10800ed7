// The labels of a batch clip, for training lip-readers: the words and phones in seconds
// (rounded to the microsecond) with the frames they span, and per output frame the 20
// mouth points of the rendered face in pixels (the 68-point model's 48-67, in its order:
// outer lip from the left corner, then inner lip), projected from the face model through
// the renderer's own camera (render::projectToImage), not detected, and their box.
#pragma once

#include "face/rig.h"
#include "image/video.h"
#include "pipeline/pipeline.h"
#include "recognition/align.h"
#include "render/render.h"
#include "speechmap/tracks.h"

#include <nlohmann/json.hpp>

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

// The crop of a mouth clip: one window for the whole clip (so it is steady), centred on
// the mouth boxes' union, 1.8 times their widest box wide (the compare video's mouth view),
// of the aspect of `crop_size`, inside the frame of `frame_size`. `frames` as mouthLabels.
image::Crop mouthCrop(const nlohmann::json& frames, const glm::ivec2& frame_size, const glm::ivec2& crop_size);

// Writes `clip`'s `frame_count` frames cropped to `crop` and scaled to `crop_size` (ffmpeg,
// H.264, the sound copied) to `path`. Throws when ffmpeg fails (naming neither file: the
// paths are temporaries).
void writeMouthClip(const std::string& clip, const image::Crop& crop, const glm::ivec2& crop_size,
                    int frame_count, const std::string& path);

}  // namespace phonoscope::batch::detail
