// Sound tracks of files libsndfile does not read (video containers), through ffmpeg.
#include "audio/audio.h"
#include "signals.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

using namespace phonoscope::audio;
using phonoscope::audio::test::amplitudeAt;
using phonoscope::audio::test::TempFolder;

TEST(SoundTrack, DecodesAVideoFilesSoundThroughFfmpeg) {
  TempFolder dir("sound_track");
  const std::string video = dir / "tone.mp4";
  // Two seconds of a 440 Hz tone muxed with a black picture.
  std::string command = "ffmpeg -nostdin -v error -y -f lavfi -i color=black:s=64x48:r=25 -f lavfi "
                        "-i sine=frequency=440:sample_rate=44100 -t 2 -c:v libx264 -c:a aac '" + video + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << "ffmpeg could not make the test video";
  EXPECT_THROW(readAudio(video), UnknownFormatError);
  Audio sound = readSoundTrack(video);
  EXPECT_EQ(sound.rate_hz, 16000);
  EXPECT_NEAR(sound.duration_s(), 2.0, 0.1);
  EXPECT_GT(amplitudeAt(sound, 440), 10 * amplitudeAt(sound, 1000));
}

TEST(SoundTrack, KeepsLibsndfilesVerdictWhenFfmpegCannotReadItEither) {
  TempFolder dir("not_audio");
  const std::string text = dir / "notes.txt";
  std::ofstream(text) << "this is not a sound\n";
  try {
    readSoundTrack(text);
    FAIL() << "a text file was read as sound";
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(text), std::string::npos) << what;
    EXPECT_NE(what.find("not a readable audio file"), std::string::npos) << what;
  }
}
