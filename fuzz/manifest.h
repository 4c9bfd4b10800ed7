// The batch manifest reader, fuzzed as CSV and as JSON lines: rows name files of a folder
// beside the manifest (clips/a.wav, clips/a.txt, clips/a.mpg, clips/link.wav to a file
// outside it); every row is read or refused with its reason, and no file outside the
// manifest's folder is taken.
#pragma once

#include "batch/batch.h"
#include "fuzz/fuzz.h"

#include <filesystem>
#include <fstream>

namespace phonoscope::fuzz {

inline void readManifest(const std::uint8_t* data, std::size_t size, const std::string& name) {
  namespace fs = std::filesystem;
  static const bool made = [] {
    const fs::path clips = fs::path(folder()) / "clips";
    fs::create_directories(clips);
    for (const char* file : {"a.wav", "a.mpg"}) std::ofstream(clips / file) << "not read";
    std::ofstream(clips / "a.txt") << "bin blue at f two now";
    std::ofstream(fs::temp_directory_path() / "phonoscope_fuzz_outside.wav") << "outside";
    fs::create_symlink(fs::temp_directory_path() / "phonoscope_fuzz_outside.wav", clips / "link.wav");
    return true;
  }();
  (void)made;
  const std::string inside = (fs::canonical(folder()) / "").string();
  for (const batch::ManifestRow& row : batch::readManifest(fileWith(data, size, name), {}))
    if (row.clip) {
      require(fs::canonical(row.clip->audio_path).string().rfind(inside, 0) == 0);
      require(row.clip->video.empty() || fs::canonical(row.clip->video_path).string().rfind(inside, 0) == 0);
    } else {
      require(!row.error.empty());
    }
}

}  // namespace phonoscope::fuzz
