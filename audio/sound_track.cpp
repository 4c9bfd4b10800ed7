// The sound track of any file: libsndfile first, then the ffmpeg program for containers it
// does not read (video files), decoded to 16-bit mono PCM through a pipe.
#include "audio/audio.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>

extern char** environ;

namespace phonoscope::audio {
namespace {

constexpr int kDecodeRateHz = 16000;

// Runs ffmpeg with its standard output on a pipe; returns the decoded samples.
// `unknown` is libsndfile's complaint, kept when ffmpeg cannot read the file either.
std::vector<float> decodeWithFfmpeg(const std::string& path, const std::string& unknown) {
  int out[2];
  if (pipe(out) != 0) throw std::runtime_error(path + ": cannot create a pipe for ffmpeg");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", 0, 0);
  std::string rate = std::to_string(kDecodeRateHz);
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-v", "error", "-i", path, "-vn", "-ac", "1",
                                   "-ar", rate, "-f", "s16le", "-"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  if (spawned != 0) {
    close(out[0]);
    throw std::runtime_error(unknown + "; the ffmpeg program (Debian package ffmpeg) is missing");
  }
  std::vector<float> samples;
  std::int16_t buffer[4096];
  std::size_t pending = 0;  // bytes of a sample split across reads
  unsigned char* bytes = reinterpret_cast<unsigned char*>(buffer);
  for (;;) {
    ssize_t n = read(out[0], bytes + pending, sizeof buffer - pending);
    if (n <= 0) break;
    pending += static_cast<std::size_t>(n);
    std::size_t whole = pending / 2;
    for (std::size_t i = 0; i < whole; ++i) samples.push_back(buffer[i] / 32768.0f);
    if (pending % 2) bytes[0] = bytes[whole * 2];
    pending %= 2;
  }
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || samples.empty())
    throw std::runtime_error(unknown + "; ffmpeg finds no sound track in it either");
  return samples;
}

}  // namespace

Audio readSoundTrack(const std::string& path) {
  try {
    return readAudio(path);
  } catch (const UnknownFormatError& unknown) {
    Audio audio;
    audio.rate_hz = kDecodeRateHz;
    audio.samples = decodeWithFfmpeg(path, unknown.what());
    return audio;
  }
}

}  // namespace phonoscope::audio
