// Inputs given on the command line as text or as a file, read and checked before the work
// starts, so that a bad one fails in a moment with one line naming it.
#pragma once

#include <string>

namespace phonoscope::cli {

// What --transcript says: the file it names (a regular file), or the argument itself;
// UTF-8, at least one word, words within recognition's limits. Throws "NAME: problem",
// NAME being the file or "--transcript".
std::string transcriptArgument(const std::string& argument);

// Text an output will hold (a file name in a report or a keys file, --names,
// --sound-file), checked as UTF-8: throws UsageError "what: not UTF-8 text".
void requireUtf8Argument(const std::string& text, const std::string& what);

}  // namespace phonoscope::cli
