// The accents of a video's own sound track, found by the audio library (which decodes a
// video's sound with the ffmpeg program).
#include "trace/trace.h"

#include "audio/audio.h"

namespace phonoscope::trace {

std::vector<int> videoAccentFrames(const std::string& video) {
  // The sound first: its ffmpeg starts while the frames' reader probes the video.
  const audio::Audio sound = audio::readSoundTrack(video);
  const audio::Analysis analysis = audio::analyse(sound, videoFrameRate(video));
  std::vector<int> frames;
  for (const audio::Accent& a : analysis.accents) frames.push_back(a.frame);
  return frames;
}

}  // namespace phonoscope::trace
