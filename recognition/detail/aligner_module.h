// Internal to the recognition library (recognition/detail/): the table of the
// recogniser's module (common/module.h), phonoscope-recognition.so, which holds
// PocketSphinx so that only the commands that align or recognise load it.
#pragma once

#include "recognition/align.h"

#include <string>
#include <vector>

namespace phonoscope::recognition::detail {

struct Decoder;  // a loaded acoustic model and dictionary, set up for one kind of search

enum class Search {
  Grammar,    // forced alignment to a word sequence (frame rate from the options)
  PhoneLoop,  // any phone sequence, weighed by the phone language model
  WordModel,  // any word sequence, weighed by the word language model
};

struct AlignerModule {
  Decoder* (*open)(const AlignOptions& options, Search search);  // throws naming what is missing
  void (*close)(Decoder* decoder);
  // Each word's pronunciations (the dictionary's, else one guessed: `guessed` says which).
  std::vector<std::vector<std::string>> (*pronounce)(Decoder* decoder, const std::string& word, bool& guessed);
  // Forced alignment of `words` (16 kHz samples) into `out`; false when the grammar's end
  // cannot be reached (the speech does not fit it).
  bool (*align)(Decoder* decoder, const std::vector<float>& samples, const std::vector<std::string>& words,
                Alignment& out);
  std::vector<speechmap::PhoneInterval> (*phones)(Decoder* decoder, const std::vector<float>& samples);
  std::vector<std::string> (*words)(Decoder* decoder, const std::vector<float>& samples);
};

}  // namespace phonoscope::recognition::detail
