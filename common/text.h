// Text in and out of Phonoscope's readers: whole files read under a size limit, numbers
// parsed whole, UTF-8 checked before text reaches a JSON writer. Every problem is one line
// naming the file (or the place in it) and what is wrong.
#pragma once

#include <cstddef>
#include <string>

namespace phonoscope::common {

// The largest text file a reader takes (keys, fits, tracks, phone timings, tables,
// manifests, transcripts): 64 MiB, far beyond any real one.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t(64) << 20;

// The whole of a regular file. Throws "path: no such file", "path: is not a file",
// "path: cannot read" or "path: larger than N MiB (the limit for WHAT)".
std::string readTextFile(const std::string& path, const std::string& what = "text file",
                         std::size_t max_bytes = kMaxTextFileBytes);

// Throws a one-line error naming `path` when it is not a readable regular file: "path:
// WHAT not found", "path: WHAT is not a file", "path: WHAT cannot be read".
void requireReadableFile(const std::string& path, const std::string& what);

// An argument that names a text file (its contents), or is the text itself (--transcript).
// A value that looks like a file name (one word holding a '/' or ending in .txt, .text,
// .lab or .trn) but names no file is an error, not a one-word text: "path: file not found".
std::string textOrFile(const std::string& argument);
bool looksLikeFileName(const std::string& text);

// `message` without the "path: " it starts with when it names `path` (a temporary file the
// user never named, say), else as it is.
std::string withoutPath(const std::string& message, const std::string& path);

// A number parsed whole from `token` (finite); throws "where: bad number 'token'".
double parseNumber(const std::string& token, const std::string& where);
// A whole frame number within +-1e9; throws "where: frame 'token' is not a whole number".
int parseFrame(const std::string& token, const std::string& where);
// A whole number in low..high written in decimal digits (a leading '-' allowed); throws
// "where: 'token' is not a whole number in LOW..HIGH".
long long parseWhole(const std::string& token, const std::string& where, long long low, long long high);

// An image size "WIDTHxHEIGHT", each side a whole number in 1..max_side; throws "where:
// 'text' is not WIDTHxHEIGHT with sides of 1..MAX pixels".
struct Size {
  int width = 0, height = 0;
};
Size parseSize(const std::string& text, const std::string& where, int max_side);

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF).
bool isUtf8(const std::string& text);
// Throws "what: not UTF-8 text" unless isUtf8(text).
void requireUtf8(const std::string& text, const std::string& what);

// Text with leading and trailing white space removed.
std::string trimmed(const std::string& text);

}  // namespace phonoscope::common
