// Stopping cleanly: when SIGINT, SIGTERM or SIGHUP stops Phonoscope, the temporaries of
// its outputs are removed and its child processes killed (and the temporaries they left in
// the folders registered for them) before it exits (with status 128 + the signal, as the
// shell reports a signalled job). SIGKILL cannot be caught: then
// the children die with their parent (common/subprocess.h) and the next output to the same
// folder removes the temporaries (common/atomic_output.h).
#pragma once

#include <filesystem>
#include <sys/types.h>

namespace phonoscope::common {

// Blocks the three signals in this thread (so in every thread started after it) and
// starts the thread that waits for them. Call first in main(), before any other thread.
void installSignalCleanup();

// What to remove or kill when a signal stops the process; removed again once done with.
void registerTemporary(const std::filesystem::path& path);
void unregisterTemporary(const std::filesystem::path& path);
void registerChild(pid_t pid);
void unregisterChild(pid_t pid);

// A folder the children write temporaries of their own into (batch workers, the output
// folder): when a signal stops the process, the children are killed and waited for, then
// their temporaries there removed (common::removeTemporariesOf).
void registerChildFolder(const std::filesystem::path& folder);

}  // namespace phonoscope::common
