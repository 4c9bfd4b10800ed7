// The JSON, TSV and exposure-sheet forms of an analysis carry what the analysis holds.
#include "audio/audio.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

namespace phonoscope::audio {
namespace {

Analysis sample() {
  Analysis a;
  a.fps = 25;
  a.duration_s = 1.0;
  a.accents = {{0.3, 7, 1.0, 0.25}, {0.61, 15, 0.5, 0.52}};
  a.pauses = {{0.0, 0.2}, {0.8, 1.0}};
  a.voiced = {{0.27, 0.7}};
  a.opening.assign(25, 0.0);
  a.opening[7] = 0.9;
  return a;
}

std::vector<std::vector<std::string>> rows(const std::string& tsv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(tsv);
  for (std::string line; std::getline(in, line);) {
    out.emplace_back();
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, '\t');) out.back().push_back(field);
  }
  return out;
}

TEST(AnalysisWriters, JsonHoldsTheAnalysis) {
  nlohmann::json j = nlohmann::json::parse(analysisJson(sample()));
  EXPECT_EQ(j["fps"], 25.0);
  EXPECT_EQ(j["duration_s"], 1.0);
  ASSERT_EQ(j["accents"].size(), 2u);
  EXPECT_EQ(j["accents"][1]["time_s"], 0.61);
  EXPECT_EQ(j["accents"][1]["frame"], 15);
  EXPECT_EQ(j["accents"][1]["strength"], 0.5);
  EXPECT_EQ(j["accents"][1]["onset_s"], 0.52);
  ASSERT_EQ(j["pauses"].size(), 2u);
  EXPECT_EQ(j["pauses"][1]["start_s"], 0.8);
  EXPECT_EQ(j["voiced"][0]["end_s"], 0.7);
  ASSERT_EQ(j["opening"].size(), 25u);
  EXPECT_EQ(j["opening"][7], 0.9);
}

TEST(AnalysisWriters, TsvHasOneRowPerAccent) {
  auto r = rows(analysisTsv(sample()));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], (std::vector<std::string>{"time_s", "frame", "strength", "onset_s"}));
  EXPECT_EQ(r[2], (std::vector<std::string>{"0.6100", "15", "0.500", "0.5200"}));
}

TEST(AnalysisWriters, ExposureSheetHasOneRowPerFrameWithMarks) {
  auto r = rows(exposureSheet(sample()));
  ASSERT_EQ(r.size(), 26u);  // header + 25 frames
  EXPECT_EQ(r[0],
            (std::vector<std::string>{"frame", "time_s", "accent", "pause", "voiced", "opening"}));
  for (int n = 0; n < 25; ++n) {
    const auto& row = r[n + 1];
    ASSERT_EQ(row.size(), 6u);
    EXPECT_EQ(row[0], std::to_string(n));
    EXPECT_NEAR(std::stod(row[1]), n / 25.0, 1e-9);
    EXPECT_EQ(row[2], n == 7 ? "1.00" : n == 15 ? "0.50" : "-") << n;
    double middle = (n + 0.5) / 25;
    bool paused = middle < 0.2 || middle >= 0.8;
    EXPECT_EQ(row[3], paused ? "pause" : "-") << n;
    EXPECT_EQ(row[4], middle >= 0.27 && middle < 0.7 ? "voiced" : "-") << n;
  }
  EXPECT_EQ(r[8][5], "0.900");
}

}  // namespace
}  // namespace phonoscope::audio
