// Modules: the parts of stages whose libraries are heavy to load (the Ceres fit, dlib's
// face tracker, PocketSphinx's recogniser) are shared objects opened on first use, so that
// a command that does not need them does not pay for loading them: `phonoscope --help`
// loads about 40 libraries, not 200.
//
// A module NAME is the file phonoscope-NAME.so; it exports one C function,
// phonoscope_module_NAME, returning its table of functions (a struct the stage declares in
// its detail/ header). It is self-contained (it carries the static libraries it uses), so
// only the table crosses between it and the program. It is looked for in
// $PHONOSCOPE_MODULE_DIR, then beside the program (modules/), then in
// ../lib/phonoscope/modules from it, then in the build tree's modules folder.
#pragma once

#include <string>

namespace phonoscope::common {

// The table module `name` exports, loaded on the first call (thread-safe). Throws
// std::runtime_error "module NAME: problem" when it cannot be found or loaded.
const void* moduleTable(const std::string& name);

template <class Table>
const Table& module(const char* name) {
  static const Table* table = static_cast<const Table*>(moduleTable(name));
  return *table;
}

}  // namespace phonoscope::common

// Defines the entry point of module NAME returning a pointer to `table`.
#define PHONOSCOPE_MODULE(NAME, table) \
  extern "C" __attribute__((visibility("default"))) const void* phonoscope_module_##NAME() { return &(table); }
