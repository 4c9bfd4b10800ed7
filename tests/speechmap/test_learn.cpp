// Learning a viseme table (speechmap/learn.h) from mouths whose table is known: clips
// animated with a "speaker's" table are learned from on top of another, and the learned
// shapes must come back toward the speaker's.
#include "speechmap/learn.h"

#include "face/mouth_model.h"
#include "face/rig.h"
#include "speechmap/phonetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sm = phonoscope::speechmap;
namespace face = phonoscope::face;

namespace {

const face::MouthModel& model() {
  static const face::MouthModel instance(face::defaultRig());
  return instance;
}

// The built-in table with the speaker's own shapes: a wider-opening /a/, a tighter /u/.
sm::VisemeTable speakersTable() {
  sm::VisemeTable t = sm::defaultVisemeTable();
  t.classes.at("open").tensions["jaw"] = 0.55;
  t.classes.at("rounded").tensions["orbicularis_oris"] = 0.4;
  return t;
}

// A clip of syllables (consonant then vowel, pauses between words) moved by `table`.
sm::LearningClip clipOf(const std::string& name, const std::vector<std::string>& syllables,
                        const sm::VisemeTable& table) {
  std::vector<sm::PhoneInterval> phones;
  double t = 0.3;
  for (std::size_t i = 0; i < syllables.size(); i += 2) {
    phones.push_back({t, t + 0.08, syllables[i], ""});
    phones.push_back({t + 0.08, t + 0.26, syllables[i + 1], ""});
    t += i % 4 == 2 ? 0.5 : 0.26;
  }
  const double fps = 25;
  const int frames = int(std::ceil((t + 0.4) * fps));
  sm::LearningClip clip;
  clip.name = name;
  clip.phones = phones;
  clip.mouth = sm::sampleTracks(sm::phoneticTracks(phones, table, fps, frames, sm::timedOptions(table.timing, fps)),
                                fps, frames, "fitted");
  return clip;
}

}  // namespace

TEST(Learn, LearnedShapesMoveTowardTheSpeakersOwn) {
  const sm::VisemeTable speaker = speakersTable(), base = sm::defaultVisemeTable();
  std::vector<sm::LearningClip> clips;
  clips.push_back(clipOf("one", {"B", "AA1", "T", "UW1", "M", "AA1", "D", "IY1", "P", "AA1", "S", "UW1"}, speaker));
  clips.push_back(clipOf("two", {"T", "AA1", "B", "UW1", "K", "AA1", "N", "UW1", "M", "IY1", "B", "AA1"}, speaker));
  clips.push_back(clipOf("three", {"D", "UW1", "P", "AA1", "T", "AA1", "M", "UW1", "S", "AA1", "K", "UW1"}, speaker));
  const sm::VisemeTable learned = sm::learnVisemeTable(clips, base, model());
  const auto gap = [&](const sm::VisemeTable& t, const char* cls, const char* p) {
    return std::abs(t.preset(cls)[p] - speaker.preset(cls)[p]);
  };
  EXPECT_LT(gap(learned, "open", "jaw"), 0.5 * gap(base, "open", "jaw"));
  EXPECT_LT(gap(learned, "rounded", "orbicularis_oris"), 0.5 * gap(base, "rounded", "orbicularis_oris"));
  EXPECT_EQ(learned.preset("fv"), base.preset("fv")) << "a class never heard keeps the base's shape";
  // The learned table follows an unseen clip of the same speaker better than the base.
  const sm::LearningClip unseen = clipOf("unseen", {"M", "UW1", "T", "AA1", "B", "AA1", "D", "UW1"}, speaker);
  const sm::LearningScore before = sm::scoreTable(unseen, base, model()), after = sm::scoreTable(unseen, learned, model());
  EXPECT_LT(std::abs(after.over_articulation - 1), std::abs(before.over_articulation - 1));
  EXPECT_GT(after.opening_r, 0.9);
}

TEST(Learn, NothingToLearnFromIsRefused) {
  EXPECT_THROW(sm::learnVisemeTable({}, sm::defaultVisemeTable(), model()), std::invalid_argument);
  sm::LearningClip silent;
  silent.name = "silent";
  silent.mouth.frame_count = 10;
  EXPECT_THROW(sm::learnVisemeTable({silent}, sm::defaultVisemeTable(), model()), std::invalid_argument);
}
