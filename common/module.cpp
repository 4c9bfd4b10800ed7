#include "common/module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <limits.h>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace phonoscope::common {
namespace {

namespace fs = std::filesystem;

fs::path programFolder() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  return n > 0 ? fs::path(std::string(buffer, std::size_t(n))).parent_path() : fs::path();
}

std::vector<fs::path> moduleFolders() {
  std::vector<fs::path> folders;
  if (const char* dir = std::getenv("PHONOSCOPE_MODULE_DIR"); dir && *dir) folders.emplace_back(dir);
  const fs::path program = programFolder();
  folders.push_back(program / "modules");
  folders.push_back(program.parent_path() / "lib" / "phonoscope" / "modules");
  folders.emplace_back(PHONOSCOPE_BUILD_MODULE_DIR);
  return folders;
}

}  // namespace

const void* moduleTable(const std::string& name) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string file = "phonoscope-" + name + ".so";
  std::string tried;
  for (const fs::path& folder : moduleFolders()) {
    const fs::path path = folder / file;
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
      tried += (tried.empty() ? "" : ", ") + folder.string();
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error("module " + name + ": " + ::dlerror());
    using Entry = const void* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, ("phonoscope_module_" + name).c_str()));
    if (!entry) throw std::runtime_error("module " + name + ": " + path.string() + " has no entry point");
    return entry();  // never closed: the program uses it until it exits
  }
  throw std::runtime_error("module " + name + ": " + file + " not found (looked in " + tried + ")");
}

}  // namespace phonoscope::common
