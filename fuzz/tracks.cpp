// The tracks reader (render, export, compare): tracks read are written back and read again
// (the same frames), posed at their first frame and resampled to 30 fps.
#include "fuzz/fuzz.h"
#include "speechmap/tracks.h"

namespace {

void readTracks(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const speechmap::FrameTracks tracks = speechmap::parseFrameTracks(fuzz::text(data, size), "tracks.json");
  const speechmap::FrameTracks again = speechmap::parseFrameTracks(speechmap::formatFrameTracks(tracks), "written");
  fuzz::require(again.frame_count == tracks.frame_count && again.tracks.size() == tracks.tracks.size());
  speechmap::snapshot(tracks, 0);
  speechmap::resample(tracks, 30);
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readTracks)
