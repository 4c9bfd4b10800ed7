// The speech map (SPEC 6): from phoneme timings, fitted keys or the audio envelope to
// per-frame tension tracks for the face. This header is the library's public face: the
// per-frame tracks file that the renderer and exporters read, plus the parts below.
#pragma once

#include "speechmap/align.h"
#include "speechmap/exposure.h"
#include "speechmap/fitted.h"
#include "speechmap/phonemes.h"
#include "speechmap/phonetic.h"
#include "speechmap/timeline.h"
#include "speechmap/visemes.h"

#include <map>
#include <string>
#include <vector>

namespace phonoscope::speechmap {

// Tension of every parameter on every frame: the output of `phonoscope sync`.
// File (JSON): {"fps":25,"frame_count":75,"method":"phonetic",
//               "tracks":{"jaw":[v0,v1,...],"orbicularis_oris":[...],...}
//               [,"visemes":["rest","closed",...]]}
// Frame i is at time i / fps; every track holds frame_count values (tensions 0..1, written
// rounded to 1e-6). method is "fitted", "phonetic" or "audio". Phonetic syncs also name
// each frame's viseme class (as the exposure sheet has it; exporters read it for shape
// hints). Unknown fields are ignored.
struct FrameTracks {
  double fps = 25.0;
  int frame_count = 0;
  std::string method;
  std::map<std::string, std::vector<double>> tracks;
  std::vector<std::string> visemes;  // empty, or frame_count class names
};

// Frames needed to cover `duration_s` at `fps` (the last frame may run past the end).
int frameCount(double duration_s, double fps);

// Evaluates every track at frames 0..frame_count-1.
FrameTracks sampleTracks(const TrackSet& tracks, double fps, int frame_count,
                         const std::string& method);

// JSON text and files. Reading validates (fps > 0, every track frame_count finite numbers)
// and throws std::runtime_error "name: problem"; writing goes through a temporary file.
std::string formatFrameTracks(const FrameTracks& tracks);
FrameTracks parseFrameTracks(const std::string& text, const std::string& name);
// Every parameter's tension at `frame` (clamped to 0..frame_count-1; empty without frames).
std::map<std::string, double> snapshot(const FrameTracks& tracks, int frame);

FrameTracks readFrameTracks(const std::string& path);
void writeFrameTracks(const std::string& path, const FrameTracks& tracks);

}  // namespace phonoscope::speechmap
