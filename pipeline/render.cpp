// The render stage: tension tracks posed on the identity's face, frame by frame, seen with
// the variation's camera, light, head motion and blinks, and written as a clip with the
// sound (render/).
#include "pipeline/pipeline.h"

#include "common/frames.h"
#include "face/face_model.h"

#include <algorithm>
#include <optional>

namespace phonoscope::pipeline {

void requireRigParameters(const speechmap::FrameTracks& tracks, const face::Rig& rig, const std::string& origin) {
  const face::Pose first = speechmap::snapshot(tracks, 0);
  try {
    face::parameterVector(rig, first);
  } catch (const std::exception& e) {
    throw std::runtime_error(origin + ": frame 0: " + e.what());
  }
}

namespace {

// The identity's face: the default one built once, another each time (a tenth of a second).
face::FaceModel faceOf(const face::Identity& identity) {
  static const face::FaceModel standard = face::defaultFace();
  return identity.seed == 0 ? standard : face::identityFace(identity);
}

// The pose of source frame `frame`: the tracks' at its time, the variation's blink on top.
face::Pose framePose(const speechmap::FrameTracks& tracks, const RenderRequest& request,
                     const std::vector<double>& blinks, int frame) {
  const double time = frame / request.clip.fps;
  face::Pose pose = speechmap::poseAt(tracks, time);
  const double blink = render::blinkAt(request.variation, blinks, time);
  if (blink > 0) pose["blink"] = std::max(blink, pose.count("blink") ? pose.at("blink") : 0.0);
  return pose;
}

}  // namespace

void renderTracks(const speechmap::FrameTracks& tracks, RenderRequest request, const std::string& path) {
  render::ClipOptions& clip = request.clip;
  if (!(clip.fps > 0)) clip.fps = tracks.fps;
  if (clip.frame_count <= 0)
    clip.frame_count = clip.audio.empty() ? common::frameCount(tracks.duration_s(), clip.fps)
                                          : soundFrames(audio::readSoundTrack(clip.audio), clip.fps);
  std::optional<face::FaceModel> model;  // a character is posed on its own mesh
  if (!request.character) model = faceOf(request.identity);
  clip.render.palette = face::identityPalette(request.identity);
  render::applyVariation(request.variation, clip.render);
  const std::vector<double> blinks = render::blinkStarts(request.variation, clip.frame_count / clip.fps);
  const bool moving = request.variation.seed != 0;
  face::Pose lastPose;
  glm::vec3 lastFocus{0.f};
  face::TriangleMesh lastMesh;
  bool posed = false;
  render::writeClip(
      [&](int frame) {
        face::Pose pose = framePose(tracks, request, blinks, frame);
        const glm::mat4 motion = render::headMotionAt(request.variation, frame / clip.fps);
        request.pose.focus = render::gazeTarget(clip.render, motion);  // the eyes meet the camera
        if (!posed || pose != lastPose || request.pose.focus != lastFocus) {  // held poses are posed once
          lastMesh = request.character ? face::poseCharacter(*request.character, pose, request.pose)
                                       : face::poseMesh(*model, pose, request.pose);
          lastPose = std::move(pose), lastFocus = request.pose.focus, posed = true;
        }
        if (!moving) return lastMesh;
        face::TriangleMesh moved = lastMesh;
        render::moveHead(moved, motion);
        return moved;
      },
      clip, path);
}

}  // namespace phonoscope::pipeline
