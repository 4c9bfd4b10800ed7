// Input files named on the command line: "-" is standard input. The readers take paths, so
// standard input is copied once into a private temporary file (common::ScratchFolder),
// which messages name "standard input". Every input may be "-" (tracks, keys, fits, phone
// timings, transcripts, tables, rigs, manifests, sound and video alike), one per command.
#pragma once

#include <string>
#include <vector>

namespace phonoscope::cli {

// `argument`, or for "-" the path of standard input's copy. Throws UsageError when a
// second input of the same command is "-".
std::string inputPath(const std::string& argument);

inline bool isStandardStream(const std::string& argument) { return argument == "-"; }

// Throws UsageError when more than one of `arguments` is "-": for a command that reads some
// inputs late, before it reads any.
void requireOneStandardInput(const std::vector<std::string>& arguments);

}  // namespace phonoscope::cli
