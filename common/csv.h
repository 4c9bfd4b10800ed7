// CSV as RFC 4180 writes it, for the readers of keys and manifests: fields split at
// commas; a "quoted" field may hold commas, line breaks and "" for a quote; CRLF or LF line
// ends; a leading UTF-8 byte order mark is skipped. Unquoted fields are trimmed of white
// space; blank lines are skipped.
#pragma once

#include <string>
#include <vector>

namespace phonoscope::common {

struct CsvRecord {
  int line = 0;                     // the line the record starts on (1 = the text's first)
  std::vector<std::string> fields;  // at least one
};

// The records of `text`, whose first line is line `first_line` of the file `name`.
// Throws "name:LINE: quote never closed".
std::vector<CsvRecord> csvRecords(const std::string& text, const std::string& name, int first_line = 1);

// A cell as RFC 4180 writes it: quoted when it holds a comma, a quote or a line break.
std::string csvCell(const std::string& text);

}  // namespace phonoscope::common
