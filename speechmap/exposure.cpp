#include "speechmap/exposure.h"

#include <cstdio>
#include <sstream>

namespace phonoscope::speechmap {

ExposureSheet blankExposureSheet(double fps, int frame_count) {
  ExposureSheet sheet;
  sheet.fps = fps;
  sheet.rows.resize(frame_count > 0 ? frame_count : 0);
  for (int f = 0; f < int(sheet.rows.size()); ++f) {
    sheet.rows[f].frame = f;
    sheet.rows[f].time_s = f / fps;
  }
  return sheet;
}

std::string exposureSheetTsv(const ExposureSheet& sheet) {
  std::ostringstream out;
  out << "frame\ttime_s\taccent\tphoneme\tviseme\tkey\tword\n";
  char number[32];
  for (const ExposureRow& row : sheet.rows) {
    std::snprintf(number, sizeof number, "%.4f", row.time_s);
    out << row.frame << '\t' << number << '\t';
    if (row.accent > 0) {
      std::snprintf(number, sizeof number, "%.3f", row.accent);
      out << number;
    }
    out << '\t' << row.phoneme << '\t' << row.viseme << '\t' << (row.key ? "K" : "") << '\t'
        << row.word << '\n';
  }
  return out.str();
}

}  // namespace phonoscope::speechmap
