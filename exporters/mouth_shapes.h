// Rhubarb Lip Sync mouth shapes (SPEC 9) from the synced mouth: each frame's tensions are
// measured through the face model's mouth (width, inner opening, protrusion; SPEC 2.8) and
// classified into A-F or X; consecutive frames of one shape become a cue. G (f, v) and H
// (long l) cannot be told from the lip measures, so they come only from a viseme hint in
// the tracks (a per-frame viseme class or phone); without one they are never produced.
#pragma once

#include "exporters/exporter.h"
#include "face/measurements.h"

#include <string>
#include <vector>

namespace phonoscope::exporters {

// Thresholds on the measured mouth, set on the default face (rest width 50 mm). The
// opening bands follow Fromkin's lip heights (SPEC 8) as the viseme table scales them
// (/a/ at jaw 0.35: a 12.9, e 10.6, i 9.4, o 7.0, u 4.7 mm), cut halfway between the
// vowels Rhubarb tells apart: i (EE) is B, e (EH) is C, a (AA) is D.
struct MouthShapeOptions {
  double closed_height_mm = 1.0;       // A: inner opening below this
  double open_height_mm = 10.0;        // C from this opening (B below it: slightly open)
  double wide_open_height_mm = 11.75;  // D from this opening
  double rounded_width = 0.8;          // E: width below this fraction of the rest width
  double puckered_width = 0.55;        // F: width below this fraction
  // X, the mouth at rest: width within this of the rest width (mm), opening and
  // protrusion within these of zero (mm).
  double rest_width_tolerance_mm = 1.0, rest_height_tolerance_mm = 0.5,
         rest_protrusion_tolerance_mm = 0.5;
  int min_cue_frames = 2;  // shorter cues are lengthened or merged (no flicker)
};

// The shape of one measured mouth: X at rest, F puckered, E rounded, A closed, D wide open,
// C open, else B. `rest_width_mm` is the face's rest width.
char classifyMouth(const face::MouthMeasures& mouth, double rest_width_mm,
                   const MouthShapeOptions& options = {});

// The shape a viseme hint forces (G for the table's f/v class, H for its l class), or 0.
// Throws for a label the viseme table does not know.
char hintedShape(const std::string& label);

// One shape per frame of the tracks, within the rig's extended shapes
// (export_options.extended_shapes). Throws "source: problem" for a track that is not a
// parameter of the default rig.
std::vector<char> frameShapes(const speechmap::FrameTracks& tracks, const ExportOptions& export_options,
                              const MouthShapeOptions& options = {});

// The mouth at rest in the rig's shapes: X, or A (closed) for a rig without X, as Rhubarb.
char restShape(const ExportOptions& options);

// A shape as Moho switch data names it: its letter, or its Preston Blair name (MBP, etc, E,
// AI, O, U, FV, L, rest for A-H, X).
std::string shapeName(char shape, ShapeNames names);

// A cue: `shape` from frame start (inclusive) to end (exclusive).
struct MouthCue {
  int start = 0, end = 0;
  char shape = 'X';
};

// Runs of equal shapes without flicker: a run shorter than min_cue_frames that is more
// salient than both neighbours (A, then G, F, D, H, E, C, B, X) takes the frames it lacks
// from a neighbour that can spare them, so a one-frame closure or peak stays seen;
// otherwise it merges with its more salient neighbour into a cue of the more salient of
// the two shapes. Neighbours left equal are merged.
std::vector<MouthCue> mouthCues(const std::vector<char>& shapes, int min_cue_frames);

// frameShapes then mouthCues.
std::vector<MouthCue> mouthCues(const speechmap::FrameTracks& tracks, const ExportOptions& export_options,
                                const MouthShapeOptions& options = {});

}  // namespace phonoscope::exporters
