// Child processes: run to completion, piped both ways, missing programs named, and no
// child outliving the thread that started it.
#include "common/subprocess.h"

#include <gtest/gtest.h>

#include <csignal>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace phonoscope::common;

TEST(Subprocess, RunsAProgramToCompletion) {
  const ProgramResult r = runProgram({"printf", "%s-%s", "a b", "c;d"});  // no shell: ';' and ' ' stay text
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "a b-c;d");
  EXPECT_EQ(runProgram({"false"}).status, 1);
}

TEST(Subprocess, PipesItsInputAndOutput) {
  ChildOptions options;
  options.pipe_input = options.pipe_output = true;
  ChildProcess cat({"cat"}, options);
  ASSERT_TRUE(cat.write("frames", 6));
  cat.closeInput();
  char buffer[16] = {};
  std::size_t n = 0;
  for (std::size_t got; (got = cat.read(buffer + n, sizeof buffer - n)) > 0;) n += got;
  EXPECT_EQ(std::string(buffer, n), "frames");
  EXPECT_EQ(cat.wait(), 0);
}

TEST(Subprocess, KeepsWhatItWroteToStandardError) {
  ChildProcess ls({"ls", "/nonexistent/phonoscope"});
  EXPECT_NE(ls.wait(), 0);
  EXPECT_NE(ls.lastErrorLine().find("/nonexistent/phonoscope"), std::string::npos) << ls.errors();
}

TEST(Subprocess, AMissingProgramIsNamed) {
  try {
    ChildOptions options;
    options.install_hint = "the phonoscope-test package";
    ChildProcess missing({"phonoscope-no-such-program"}, options);
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "phonoscope-no-such-program: cannot run the program (No such file or directory; install the "
                 "phonoscope-test package)");
  }
}

// A process that starts `sleep` and is then killed with SIGKILL: the sleep dies with it.
TEST(Subprocess, AChildDiesWithItsParent) {
  int report[2];
  ASSERT_EQ(pipe(report), 0);
  const pid_t parent = fork();
  if (parent == 0) {
    ChildProcess sleeper({"sleep", "30"});
    const pid_t pid = sleeper.pid();
    ssize_t ignored = ::write(report[1], &pid, sizeof pid);
    (void)ignored;
    pause();
    _exit(0);
  }
  pid_t sleeper = 0;
  ASSERT_EQ(read(report[0], &sleeper, sizeof sleeper), ssize_t(sizeof sleeper));
  kill(parent, SIGKILL);
  waitpid(parent, nullptr, 0);
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = kill(sleeper, 0) != 0;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "sleep " << sleeper << " outlived its parent";
  close(report[0]), close(report[1]);
}
