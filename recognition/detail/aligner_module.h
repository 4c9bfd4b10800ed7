// Internal to the recognition library (recognition/detail/): the table of the
// recogniser's module (common/module.h), phonoscope-recognition.so, which holds
// PocketSphinx so that only the commands that align or recognise load it.
#pragma once

#include "recognition/align.h"

#include <string>
#include <vector>

namespace phonoscope::recognition::detail {

struct Decoder;  // a loaded acoustic model and dictionary (the module's)

struct AlignerModule {
  Decoder* (*open)(const AlignOptions& options);  // throws naming what is missing
  void (*close)(Decoder* decoder);
  Alignment (*align)(Decoder* decoder, const std::vector<float>& samples, double rate_hz,
                     const std::string& transcript);
};

}  // namespace phonoscope::recognition::detail
