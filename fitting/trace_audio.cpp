// The accents of a video's own sound track: the ffmpeg program extracts the sound to a
// temporary WAV, the audio library finds the accents.
#include "fitting/trace.h"

#include "audio/audio.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

extern char** environ;

namespace phonoscope::fitting {

namespace {

namespace fs = std::filesystem;

// A temporary file removed when it goes out of scope.
struct TemporaryFile {
  explicit TemporaryFile(const std::string& extension) {
    static std::atomic<int> counter{0};
    path = fs::temp_directory_path() /
           ("phonoscope-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + extension);
  }
  ~TemporaryFile() {
    std::error_code ignored;
    fs::remove(path, ignored);
  }
  fs::path path;
};

// Runs a program with arguments (no shell), its standard error to `log`. Returns the exit
// status, or -1 when the program could not be started.
int run(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid;
  int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

std::vector<int> videoAccentFrames(const std::string& video, double fps) {
  TemporaryFile wav(".wav"), log(".log");
  // ffmpeg needs the '-i' input to be read as a file name even if it starts with '-'.
  std::string input = fs::path(video).is_absolute() ? video : "./" + video;
  int status = run({"ffmpeg", "-nostdin", "-v", "error", "-y", "-i", input, "-vn", "-ac", "1", "-ar", "16000",
                    "-c:a", "pcm_s16le", wav.path.string()},
                   log.path);
  if (status < 0) throw std::runtime_error("ffmpeg: cannot run it (Debian package ffmpeg) to read the sound of " + video);
  if (status != 0 || !fs::exists(wav.path) || fs::file_size(wav.path) <= 44) {
    std::string why = lastLine(log.path);
    throw std::runtime_error(video + ": no sound track to find accents in" + (why.empty() ? "" : " (ffmpeg: " + why + ")"));
  }
  audio::Analysis analysis = audio::analyse(audio::readAudio(wav.path.string()), fps);
  std::vector<int> frames;
  for (const audio::Accent& a : analysis.accents) frames.push_back(a.frame);
  return frames;
}

}  // namespace phonoscope::fitting
