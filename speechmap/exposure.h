// The exposure sheet (SPEC 6, thesis 5.3.1): the animator's frame-by-frame table of the
// sound track, one row per frame, written as TSV for reading beside the tracks.
#pragma once

#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct ExposureRow {
  int frame = 0;
  double time_s = 0.0;   // frame / fps
  double accent = 0.0;   // accent strength on this frame, 0 when unmarked
  std::string phoneme;   // phones starting in this frame, space separated
  std::string viseme;    // the viseme class in force at the frame's middle
  bool key = false;      // a tension key falls on this frame
  std::string word;      // the word starting in this frame
};

struct ExposureSheet {
  double fps = 25.0;
  std::vector<ExposureRow> rows;  // rows[i].frame == i
};

// Rows for frames 0..frame_count-1 with their times and nothing marked.
ExposureSheet blankExposureSheet(double fps, int frame_count);

// Header line, then one line per row: frame time_s accent phoneme viseme key word
// (accent with three decimals or empty, key "K" or empty).
std::string exposureSheetTsv(const ExposureSheet& sheet);

}  // namespace phonoscope::speechmap
