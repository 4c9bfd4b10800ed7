// Learning the viseme table from the GRID clips (pipeline::learningClip, speechmap/learn.h),
// each clip left out in turn: the table learned from the other four syncs the fifth. The
// scores are printed for the README; the floors catch a learner that breaks.
#include "pipeline/pipeline.h"

#include "face/mouth_model.h"
#include "face/rig.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
namespace pipeline = phonoscope::pipeline;
namespace sm = phonoscope::speechmap;

TEST(LearnGrid, EachClipLeftOutIsSyncedByTheTableOfTheOthers) {
  const fs::path grid = fs::path(PHONOSCOPE_SHARED_DIR) / "corpora" / "grid";
  if (!fs::exists(grid / "bbaf2n.mpg")) GTEST_SKIP() << "GRID clips absent: " << grid;
  const std::pair<const char*, const char*> kClips[] = {{"bbaf2n", "bin blue at f two now"},
                                                        {"lbax4n", "lay blue at x four now"},
                                                        {"pwij3p", "place white in j three please"},
                                                        {"sbwe5n", "set blue with e five now"},
                                                        {"swiz3n", "set white in z three now"}};
  std::vector<sm::LearningClip> clips;
  for (const auto& [name, words] : kClips) {
    pipeline::LearningSource source;
    source.name = name, source.video = (grid / (std::string(name) + ".mpg")).string(), source.transcript = words;
    clips.push_back(pipeline::learningClip(source));
  }
  const phonoscope::face::MouthModel model(phonoscope::face::defaultRig());
  double learned_r = 0, base_r = 0, learned_oa = 0;
  for (std::size_t i = 0; i < clips.size(); ++i) {
    std::vector<sm::LearningClip> others = clips;
    others.erase(others.begin() + long(i));
    const sm::VisemeTable table = sm::learnVisemeTable(others, sm::defaultVisemeTable(), model);
    EXPECT_EQ(table.about.find(clips[i].name), std::string::npos) << "the left-out clip is not learned from";
    const sm::LearningScore learned = sm::scoreTable(clips[i], table, model);
    const sm::LearningScore base = sm::scoreTable(clips[i], sm::defaultVisemeTable(), model);
    std::printf("%s: built-in r %.3f oa %.2f, learned without it r %.3f oa %.2f\n", clips[i].name.c_str(),
                base.opening_r, base.over_articulation, learned.opening_r, learned.over_articulation);
    EXPECT_GT(learned.opening_r, 0.4) << clips[i].name;
    learned_r += learned.opening_r / double(clips.size()), base_r += base.opening_r / double(clips.size());
    learned_oa += learned.over_articulation / double(clips.size());
  }
  std::printf("mean r: built-in %.3f, learned (left out) %.3f; learned over-articulation %.2f\n", base_r, learned_r,
              learned_oa);
  EXPECT_GT(learned_r, 0.55);
  EXPECT_GT(learned_oa, 0.7);
  EXPECT_LT(learned_oa, 1.3);
}
