// The aligner's public face: the decoding is done in the recogniser's module
// (recognition/module/), loaded on first use.
#include "recognition/align.h"

#include "common/module.h"
#include "recognition/detail/aligner_module.h"

namespace phonoscope::recognition {
namespace {

const detail::AlignerModule& alignerModule() { return common::module<detail::AlignerModule>("recognition"); }

}  // namespace

Aligner::Aligner(const AlignOptions& options) : decoder_(alignerModule().open(options)) {}

Aligner::~Aligner() { alignerModule().close(decoder_); }

Alignment Aligner::align(const std::vector<float>& samples, double rate_hz, const std::string& transcript) {
  return alignerModule().align(decoder_, samples, rate_hz, transcript);
}

}  // namespace phonoscope::recognition
