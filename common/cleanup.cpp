#include "common/cleanup.h"

#include "common/atomic_output.h"

#include <cerrno>
#include <csignal>
#include <mutex>
#include <set>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

namespace phonoscope::common {
namespace {

struct Registry {
  std::mutex mutex;
  std::set<std::filesystem::path> temporaries;
  std::set<pid_t> children;
  std::set<std::filesystem::path> child_folders;
};

Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: the signal thread may outlive main
  return *r;
}

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  return set;
}

[[noreturn]] void cleanUpAndExit(int signal) {
  Registry& r = registry();
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    for (pid_t child : r.children) ::kill(child, SIGKILL);
    if (!r.child_folders.empty())
      for (pid_t child : r.children) {
        while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
        }
        for (const auto& folder : r.child_folders) removeTemporariesOf(folder, child);
      }
    std::error_code ignored;
    for (const auto& path : r.temporaries) std::filesystem::remove_all(path, ignored);
  }
  ::_exit(128 + signal);
}

}  // namespace

void installSignalCleanup() {
  const sigset_t set = stopSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int signal = 0;
    while (sigwait(&set, &signal) != 0) {
    }
    cleanUpAndExit(signal);
  }).detach();
}

void registerTemporary(const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().temporaries.insert(path);
}

void unregisterTemporary(const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().temporaries.erase(path);
}

void registerChildFolder(const std::filesystem::path& folder) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().child_folders.insert(folder);
}

void registerChild(pid_t pid) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().children.insert(pid);
}

void unregisterChild(pid_t pid) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().children.erase(pid);
}

}  // namespace phonoscope::common
