// A comparison of syncs as a researcher reports it (SPEC 7): every candidate scored
// against the reference, the first one's differences from each other one, as a table for
// the terminal and as the JSON report (scores, differences, bilabial frames, every
// per-frame series).
#pragma once

#include "compare/compare.h"
#include "speechmap/tracks.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace phonoscope::compare {

struct Candidate {
  std::string name;              // as the table and report name it
  std::string file;              // as the report names it (empty: not from a file)
  speechmap::FrameTracks tracks;
};

struct Comparison {
  MouthSeries reference;
  std::vector<int> bilabial_frames;
  std::vector<Candidate> candidates;
  std::vector<MouthSeries> series;  // each candidate measured through the face model
  std::vector<SyncScore> scores;
};

// Measures and scores every candidate. Throws "file: F fps, the reference has G" when a
// candidate's frame rate is not the reference's.
Comparison compareSyncs(const MouthSeries& reference, const std::vector<int>& bilabial_frames,
                        std::vector<Candidate> candidates, const face::MouthModel& model);

// The table: a header, one row per candidate, then a line per difference of the first.
std::string scoreTable(const Comparison& comparison);

// The report: {"reference":REFERENCE,"frames","bilabial_frames","reference_series",
// "syncs":[{"name","file","method",scores...,"series"}],"differences":[...]}.
nlohmann::json reportJson(const Comparison& comparison, const std::string& reference_file);

}  // namespace phonoscope::compare
