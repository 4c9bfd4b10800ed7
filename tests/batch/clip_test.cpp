// One row's outputs: a row is done only when its metadata, committed last, holds its
// request and its clip is there; a crash between the clip and the metadata leaves a row to
// do, and a metadata that cannot be written leaves no clip at its final name.
#include "batch/batch.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace phonoscope::batch;

namespace {

struct Folder {
  fs::path path = fs::temp_directory_path() / ("phonoscope_batch_clip_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

ClipRequest request(const fs::path& audio) {
  ClipRequest clip;
  clip.row = 1;
  clip.id = "0001";
  clip.audio = "speech.wav";
  clip.audio_path = audio;
  clip.transcript = "bin blue";
  clip.view = "front";
  clip.size = "64x48";
  return clip;
}

void writeMetadata(const fs::path& folder, const ClipRequest& clip) {
  std::ofstream(metadataPath(folder, clip.id)) << nlohmann::json{{"request", requestJson(clip)}}.dump();
}

}  // namespace

TEST(BatchRow, DoneOnlyWithItsMetadataAndClip) {
  Folder f;
  const ClipRequest clip = request(f.path / "speech.wav");
  EXPECT_EQ(rowState(f.path, clip), RowState::ToDo);
  std::ofstream(clipPath(f.path, clip.id)) << "a clip";  // a crash after the clip's commit
  EXPECT_EQ(rowState(f.path, clip), RowState::ToDo);
  writeMetadata(f.path, clip);
  EXPECT_EQ(rowState(f.path, clip), RowState::Done);
  ClipRequest other = clip;
  other.view = "side";
  EXPECT_EQ(rowState(f.path, other), RowState::Conflict);
  fs::remove(clipPath(f.path, clip.id));
  EXPECT_EQ(rowState(f.path, clip), RowState::ToDo);
  fs::remove(metadataPath(f.path, clip.id));
  fs::create_directories(metadataPath(f.path, clip.id) / "inside");  // not a batch's
  EXPECT_EQ(rowState(f.path, clip), RowState::Conflict);
  try {
    clearRow(f.path, clip.id);
    FAIL() << "a folder at the metadata's name was removed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0001.json: a folder, not the row's output (nothing removed)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::exists(metadataPath(f.path, clip.id) / "inside"));
}

// The request names its audio in bytes that are not UTF-8 (the manifest reader refuses
// them; here they reach the writer): the clip is rendered, the metadata cannot be
// written, and the clip does not stay at its final name without it.
TEST(BatchRow, AMetadataThatCannotBeWrittenLeavesNoClip) {
  Folder f;
  const fs::path wav = f.path / "speech.wav";
  ASSERT_EQ(std::system(("espeak-ng -w '" + wav.string() + "' 'bin blue' 2>/dev/null").c_str()), 0);
  const fs::path out = f.path / "out";
  fs::create_directories(out);
  ClipRequest clip = request(wav);
  clip.audio = "speech\xFF.wav";
  EXPECT_ANY_THROW(makeClip(clip, out));
  EXPECT_TRUE(fs::is_empty(out)) << "left: " << fs::directory_iterator(out)->path();
  EXPECT_EQ(rowState(out, clip), RowState::ToDo);
}
