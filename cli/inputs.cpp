#include "cli/inputs.h"

#include "cli/command.h"

#include "common/text.h"
#include "recognition/align.h"

#include <filesystem>
#include <stdexcept>

namespace phonoscope::cli {

std::string transcriptArgument(const std::string& argument) {
  std::error_code error;
  const bool file = std::filesystem::is_regular_file(argument, error);
  const std::string text = common::textOrFile(argument);
  const std::string name = file ? argument : "--transcript";
  if (recognition::transcriptWords(text, name).empty()) throw std::runtime_error(name + ": no words to align");
  return text;
}

void requireUtf8Argument(const std::string& text, const std::string& what) {
  if (!common::isUtf8(text)) throw UsageError(what + ": not UTF-8 text (an output holds it)");
}

}  // namespace phonoscope::cli
