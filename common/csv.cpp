#include "common/csv.h"

#include "common/text.h"

#include <cctype>
#include <stdexcept>

namespace phonoscope::common {

std::vector<CsvRecord> csvRecords(const std::string& text, const std::string& name, int first_line) {
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  bool quoted = false, inQuotes = false, any = false;
  int line = first_line, quoteLine = 0;
  record.line = line;
  auto endField = [&] {
    record.fields.push_back(quoted ? field : trimmed(field));
    field.clear();
    quoted = false;
  };
  auto endRecord = [&] {
    endField();
    if (any) records.push_back(record);
    record = CsvRecord{};
    any = false;
  };
  const std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (inQuotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"', ++i;
      } else if (c == '"') {
        inQuotes = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    if (c == '\n' || c == '\r') {
      endRecord();
      record.line = ++line;
    } else if (c == ',') {
      endField();
      any = true;
    } else if (c == '"' && trimmed(field).empty()) {
      field.clear(), quoted = inQuotes = any = true, quoteLine = line;
    } else {
      field += c;
      any = any || !std::isspace(static_cast<unsigned char>(c));
    }
  }
  if (inQuotes) throw std::runtime_error(name + ":" + std::to_string(quoteLine) + ": quote never closed");
  endRecord();
  return records;
}

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace phonoscope::common
