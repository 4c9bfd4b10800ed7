// Clips written through ffmpeg and as PNG frames, checked with ffprobe: frame count,
// frame rate, size, sound; slow motion, captions, silent clips; bad input.
#include "render/render.h"
#include "probe.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace phonoscope;
using namespace phonoscope::render;
using phonoscope::image::readPng;
namespace fs = std::filesystem;

namespace {

// A ball moving left to right: frame i of n at x = -60 + 120 i / n.
FrameSource movingBall(int n) {
  return [n](int i) {
    return test::sphere({-60.f + 120.f * i / std::max(1, n - 1), 40, 0}, 20, 16, face::Material::Lip);
  };
}

ClipOptions smallClip() {
  ClipOptions o;
  o.render.width = 96, o.render.height = 72;
  o.fps = 25;
  return o;
}

fs::path freshFolder(const std::string& name) {
  fs::path folder = test::tempPath(name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

}  // namespace

TEST(Clip, VideoWithSoundHasTheRightFramesRateSizeAndAudio) {
  std::string wav = test::sineWav("clip_sound.wav", 1.3);
  ClipOptions o = smallClip();
  o.audio = wav;
  o.frame_count = 33;  // ceil(1.3 s * 25 fps), as the pipeline counts the sound's frames
  ClipFrames frames = clipFrames(o);
  EXPECT_EQ(frames.source, 33);  // ceil(1.3 s * 25 fps)
  EXPECT_EQ(frames.output, 33);
  std::string out = (freshFolder("clip_video") / "clip.mp4").string();
  double lastProgress = 0;
  o.progress = [&](double f) {
    EXPECT_GE(f, lastProgress);
    lastProgress = f;
  };
  writeClip(movingBall(33), o, out);
  EXPECT_DOUBLE_EQ(lastProgress, 1.0);
  test::StreamInfo video, audio;
  test::probe(out, video, audio);
  ASSERT_TRUE(video.present);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.frames, 33);
  EXPECT_EQ(video.frame_rate, "25/1");
  EXPECT_EQ(video.width, 96);
  EXPECT_EQ(video.height, 72);
  ASSERT_TRUE(audio.present);
  EXPECT_EQ(audio.codec, "aac");
  EXPECT_NEAR(audio.duration_s, 1.3, 0.03);
  // Picture and sound end together: the video covers the sound by less than a frame.
  EXPECT_GE(video.frames / 25.0, 1.3);
  EXPECT_LT(video.frames / 25.0 - 1.3, 1 / 25.0);
}

TEST(Clip, SilentClipFollowsTheSoundButHasNoAudioStream) {
  ClipOptions o = smallClip();
  o.audio = test::sineWav("clip_silent.wav", 0.5);
  o.silent = true;
  o.fps = 24;
  o.frame_count = 12;  // 0.5 s at 24 fps
  std::string out = (freshFolder("clip_silent") / "clip.mp4").string();
  writeClip(movingBall(12), o, out);
  test::StreamInfo video, audio;
  test::probe(out, video, audio);
  EXPECT_EQ(video.frames, 12);
  EXPECT_EQ(video.frame_rate, "24/1");
  EXPECT_FALSE(audio.present);
}

TEST(Clip, PngFramesAreNumberedAndMatchTheSource) {
  fs::path folder = freshFolder("clip_frames");
  ClipOptions o = smallClip();
  o.frame_count = 5;
  o.format = clipFormatFor(folder.string() + "/");
  ASSERT_EQ(o.format, ClipFormat::PngFrames);
  writeClip(movingBall(5), o, folder.string());
  Renderer renderer(o.render);
  for (int i = 0; i < 5; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    Image frame = readPng((folder / name).string());
    EXPECT_LT(test::meanDifference(frame, renderer.render(movingBall(5)(i))), 0.01) << name;
  }
  EXPECT_FALSE(fs::exists(folder / "000005.png"));
}

// Slow motion at half speed: every source frame held for two output frames; the sound,
// when asked for, stretched to twice its length.
TEST(Clip, SlowMotionHoldsFramesAndStretchesTheSoundOnlyWhenAsked) {
  fs::path folder = freshFolder("clip_slow");
  ClipOptions o = smallClip();
  o.frame_count = 4;
  o.speed = 0.5;
  o.format = ClipFormat::PngFrames;
  EXPECT_EQ(clipFrames(o).output, 8);
  writeClip(movingBall(4), o, folder.string());
  for (int i = 0; i < 8; i += 2) {
    char a[16], b[16], c[16];
    std::snprintf(a, sizeof a, "%06d.png", i);
    std::snprintf(b, sizeof b, "%06d.png", i + 1);
    std::snprintf(c, sizeof c, "%06d.png", (i + 2) % 8);
    Image first = readPng((folder / a).string()), held = readPng((folder / b).string());
    EXPECT_EQ(first.rgb, held.rgb);
    EXPECT_GT(test::meanDifference(first, readPng((folder / c).string())), 0.1);
  }

  ClipOptions video = smallClip();
  video.audio = test::sineWav("clip_slow.wav", 0.8);
  video.frame_count = 20;  // 0.8 s at 25 fps
  video.speed = 0.5;
  std::string dropped = (folder / "dropped.mp4").string(), kept = (folder / "kept.mp4").string();
  writeClip(movingBall(20), video, dropped);
  video.slowed_sound = true;
  writeClip(movingBall(20), video, kept);
  test::StreamInfo v, a;
  test::probe(dropped, v, a);
  EXPECT_EQ(v.frames, 40);  // ceil(0.8 s * 25 / 0.5)
  EXPECT_FALSE(a.present);
  test::probe(kept, v, a);
  EXPECT_EQ(v.frames, 40);
  ASSERT_TRUE(a.present);
  EXPECT_NEAR(a.duration_s, 1.6, 0.05);
}

// A held pose gives the same mesh: drawn once, written for every frame it is held.
TEST(Clip, HeldPosesKeepTheirFramesInOrder) {
  fs::path folder = freshFolder("clip_held");
  ClipOptions o = smallClip();
  o.frame_count = 7;
  o.format = ClipFormat::PngFrames;
  FrameSource ball = movingBall(7);
  FrameSource held = [&](int i) { return ball(i < 3 ? 0 : i == 5 ? 4 : i); };  // 0 0 0 3 4 4 6
  writeClip(held, o, folder.string());
  Renderer renderer(o.render);
  for (int i = 0; i < 7; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    EXPECT_LT(test::meanDifference(readPng((folder / name).string()), renderer.render(held(i))), 0.01) << name;
  }
  EXPECT_FALSE(fs::exists(folder / "000007.png"));
}

TEST(Clip, CaptionIsBurnedIntoEveryFrame) {
  fs::path plain = freshFolder("clip_plain"), captioned = freshFolder("clip_caption");
  ClipOptions o = smallClip();
  o.frame_count = 2;
  o.format = ClipFormat::PngFrames;
  writeClip(movingBall(2), o, plain.string());
  o.caption = "pa ba ma";
  writeClip(movingBall(2), o, captioned.string());
  for (const char* name : {"000000.png", "000001.png"}) {
    Image a = readPng((plain / name).string()), b = readPng((captioned / name).string());
    Image expected = a;
    phonoscope::image::Caption("pa ba ma", a.width, a.height).draw(expected);
    EXPECT_EQ(b.rgb, expected.rgb);
    EXPECT_NE(a.rgb, b.rgb);
  }
}

TEST(Clip, BadInputIsReportedWithThePath) {
  ClipOptions o = smallClip();
  fs::path folder = freshFolder("clip_bad");
  o.frame_count = 3;
  for (const std::string& sound : {std::string("/nonexistent/sound.wav"), (folder / "notes.wav").string()}) {
    test::shell("echo 'not a sound' > " + test::shellQuoted((folder / "notes.wav").string()));
    o.audio = sound;
    const std::string out = (folder / "clip.mp4").string();
    try {
      writeClip(movingBall(3), o, out);
      ADD_FAILURE() << sound;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(out + ": ffmpeg", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(sound), std::string::npos) << e.what();
    }
  }
  o = smallClip();
  EXPECT_THROW(clipFrames(o), std::runtime_error);  // no frames
  o.frame_count = 3;
  o.fps = 0;
  EXPECT_THROW(clipFrames(o), std::runtime_error);
  o.fps = 25;
  o.render.width = 95;  // H.264 4:2:0 needs even sizes
  EXPECT_THROW(clipFrames(o), std::runtime_error);
  o.render.width = 96;
  // ffmpeg cannot write into a missing folder: its message is passed on.
  try {
    writeClip(movingBall(3), o, "/nonexistent-folder/clip.mp4");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/clip.mp4: ffmpeg"), std::string::npos) << e.what();
  }
  // A source that fails stops the clip with its error.
  FrameSource failing = [](int i) -> face::TriangleMesh {
    if (i == 2) throw std::runtime_error("pose: bad frame");
    return test::sphere({0, 40, 0}, 20, 8, face::Material::Skin);
  };
  EXPECT_THROW(writeClip(failing, o, (folder / "failing.mp4").string()), std::runtime_error);
}
