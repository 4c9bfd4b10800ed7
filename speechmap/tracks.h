// Tension tracks: every parameter's tension on every frame, the output of every sync and
// the input of the renderer, the exporters and the comparison. One model, one reader.
//
// File (JSON), either shape:
//   {"fps":25,"frame_count":75,"method":"phonetic",
//    "tracks":{"jaw":[v0,v1,...],"orbicularis_oris":[...],...}[,"visemes":["rest",...]]
//    [,"key_frames":[0,4,...]]}
//   {"fps":25,"frames":[{"jaw":0.3,"orbicularis_oris":0.1[,"viseme":"open"]},...]}
// Frame i is at time i / fps (frames from 0, common/frames.h). Tensions are in 0..1 and
// written rounded to 1e-6; a parameter absent from a frame object is at rest (0) there.
// method is "fitted", "phonetic", "audio" or absent. Phonetic syncs also name each
// frame's viseme class (exporters read it for shape hints); fitted syncs list the frames
// their keys came from (the comparison scores the frames between them too); "sound_file",
// when present, is the sound the tracks were synced to (exporters name it as Rhubarb does). Unknown
// fields are ignored.
#pragma once

#include "common/frames.h"
#include "face/pose.h"
#include "speechmap/timeline.h"

#include <map>
#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct FrameTracks {
  double fps = 25.0;
  int frame_count = 0;
  std::string method;
  std::map<std::string, std::vector<double>> tracks;  // frame_count values each
  std::vector<std::string> visemes;                   // empty, or frame_count labels
  std::vector<int> key_frames;                        // a fitted sync's keys (its traced frames)
  std::string sound_file;                             // the sound synced to (absolute), or empty

  double duration_s() const { return fps > 0 ? frame_count / fps : 0.0; }
};

// The largest frame count a tracks file may hold: common::kMaxFrames (1,000,000).
using common::kMaxFrames;

// Evaluates every track at frames 0..frame_count-1.
FrameTracks sampleTracks(const TrackSet& tracks, double fps, int frame_count, const std::string& method);

// Every parameter's tension at `frame` (clamped to 0..frame_count-1; empty without frames).
face::Pose snapshot(const FrameTracks& tracks, int frame);

// The pose at `time_s`: linear between neighbouring frames, held at the ends (for
// rendering at another frame rate).
face::Pose poseAt(const FrameTracks& tracks, double time_s);

// The same motion at another frame rate, the duration kept: tensions linear between the
// source frames, the viseme label of the nearest earlier frame. Throws past kMaxFrames.
FrameTracks resample(const FrameTracks& tracks, double fps);

// JSON text. Parsing validates and throws std::runtime_error "name: problem" for a file
// that is not a tracks file, fps not a positive number, more than kMaxFrames frames, a
// track of another length than the others, a value that is not a finite number in 0..1,
// or viseme labels that are not printable strings, one per frame.
std::string formatFrameTracks(const FrameTracks& tracks);
FrameTracks parseFrameTracks(const std::string& text, const std::string& name);
FrameTracks readFrameTracks(const std::string& path);  // "path: problem"

// The parameters of `tracks` in export order: face::mouthParameters() first, then the
// others by name.
std::vector<std::string> parameterOrder(const FrameTracks& tracks);

}  // namespace phonoscope::speechmap
