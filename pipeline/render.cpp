// The render stage: tension tracks posed on the default face, frame by frame, and written
// as a clip with the sound (render/).
#include "pipeline/pipeline.h"

#include "common/frames.h"
#include "face/face_model.h"

namespace phonoscope::pipeline {

void requireRigParameters(const speechmap::FrameTracks& tracks, const face::Rig& rig, const std::string& origin) {
  const face::Pose first = speechmap::snapshot(tracks, 0);
  try {
    face::parameterVector(rig, first);
  } catch (const std::exception& e) {
    throw std::runtime_error(origin + ": frame 0: " + e.what());
  }
}

void renderTracks(const speechmap::FrameTracks& tracks, RenderRequest request, const std::string& path) {
  render::ClipOptions& clip = request.clip;
  if (!(clip.fps > 0)) clip.fps = tracks.fps;
  if (clip.frame_count <= 0)
    clip.frame_count = clip.audio.empty() ? common::frameCount(tracks.duration_s(), clip.fps)
                                          : soundFrames(audio::readSoundTrack(clip.audio), clip.fps);
  static const face::FaceModel model = face::defaultFace();
  face::Pose lastPose;
  face::TriangleMesh lastMesh;
  bool posed = false;
  render::writeClip(
      [&](int frame) {
        face::Pose pose = speechmap::poseAt(tracks, frame / clip.fps);
        if (!posed || pose != lastPose) {  // held poses are posed once
          lastMesh = request.character ? face::poseCharacter(*request.character, pose, request.pose)
                                       : face::poseMesh(model, pose, request.pose);
          lastPose = std::move(pose), posed = true;
        }
        return lastMesh;
      },
      clip, path);
}

}  // namespace phonoscope::pipeline
