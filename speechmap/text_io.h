// Internal to the speech map library: whole-file text reading and atomic writing with
// one-line "path: problem" errors.
#pragma once

#include <string>

namespace phonoscope::speechmap::detail {

std::string readTextFile(const std::string& path);
// Writes to a temporary beside `path`, then renames it into place.
void writeTextFileAtomically(const std::string& path, const std::string& text);
// A number parsed whole from `token` (finite); throws "where: bad number 'token'".
double parseNumber(const std::string& token, const std::string& where);
int parseFrame(const std::string& token, const std::string& where);

}  // namespace phonoscope::speechmap::detail
