// Phonetic sync against the traced mouth (issue 7): on each GRID clip, the jaw track from
// the aligned transcript correlates with the traced inner-lip opening (r >= 0.5 at the
// best lag) and that lag is within one frame of zero.
#include "audio/audio.h"
#include "trace/trace.h"
#include "common/frames.h"
#include "recognition/align.h"
#include "speechmap/speechmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace sm = phonoscope::speechmap;
namespace fs = std::filesystem;
namespace recognition = phonoscope::recognition;
namespace common = phonoscope::common;

namespace {

// Pearson correlation of reference[f + lag] with candidate[f], frames with a face only.
double correlation(const std::vector<double>& reference, const std::vector<double>& candidate, int lag) {
  double sr = 0, sc = 0, n = 0;
  for (int f = 0; f < int(candidate.size()); ++f) {
    const int g = f + lag;
    if (g < 0 || g >= int(reference.size()) || std::isnan(reference[g])) continue;
    sr += reference[g], sc += candidate[f], n += 1;
  }
  const double mr = sr / n, mc = sc / n;
  double rc = 0, rr = 0, cc = 0;
  for (int f = 0; f < int(candidate.size()); ++f) {
    const int g = f + lag;
    if (g < 0 || g >= int(reference.size()) || std::isnan(reference[g])) continue;
    rc += (reference[g] - mr) * (candidate[f] - mc);
    rr += (reference[g] - mr) * (reference[g] - mr);
    cc += (candidate[f] - mc) * (candidate[f] - mc);
  }
  return rc / std::sqrt(rr * cc);
}

}  // namespace

TEST(SyncReference, PhoneticJawFollowsTheTracedOpeningOnGrid) {
  const fs::path grid = fs::path(PHONOSCOPE_SHARED_DIR) / "corpora/grid";
  if (!fs::is_directory(grid)) GTEST_SKIP() << "GRID clips absent";
  if (!fs::is_directory(recognition::AlignOptions{}.model_dir)) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  if (!fs::exists(phonoscope::trace::kDefaultLandmarkModel)) GTEST_SKIP() << "libdlib-data absent";
  const phonoscope::trace::LandmarkModel model;
  recognition::Aligner aligner;
  const std::pair<const char*, const char*> clips[] = {
      {"bbaf2n", "bin blue at f two now"}, {"lbax4n", "lay blue at x four now"},
      {"pwij3p", "place white in j three please"}, {"sbwe5n", "set blue with e five now"},
      {"swiz3n", "set white in z three now"}};
  for (const auto& [name, sentence] : clips) {
    SCOPED_TRACE(name);
    const fs::path video = grid / (std::string(name) + ".mpg");
    const fs::path wav = fs::temp_directory_path() / (std::string(name) + std::to_string(::getpid()) + ".wav");
    ASSERT_EQ(std::system(("ffmpeg -nostdin -loglevel error -y -i '" + video.string() +
                           "' -vn -ac 1 -ar 16000 -c:a pcm_s16le '" + wav.string() + "'").c_str()), 0);
    const phonoscope::audio::Audio sound = phonoscope::audio::readAudio(wav.string());
    fs::remove(wav);
    const std::vector<double> opening =
        phonoscope::trace::innerOpenings(phonoscope::trace::traceVideo(video.string(), model));
    const int frames = common::frameCount(sound.duration_s(), 25.0);
    const recognition::Alignment al = aligner.align(sound.samples, sound.rate_hz, sentence);
    const sm::FrameTracks tracks = sm::sampleTracks(
        sm::phoneticTracks(al.phones, sm::defaultVisemeTable(), 25.0, frames), 25.0, frames, "phonetic");
    int bestLag = 0;
    double best = -2;
    for (int lag = -5; lag <= 5; ++lag) {
      const double r = correlation(opening, tracks.tracks.at("jaw"), lag);
      if (r > best) best = r, bestLag = lag;
    }
    EXPECT_GE(best, 0.5);
    EXPECT_LE(std::abs(bestLag), 1);
  }
}
