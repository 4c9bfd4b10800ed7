// Pearson correlation at a lag and at its best lag, and total variation, against values
// worked by hand.
#include "common/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phonoscope::common;

TEST(Statistics, PearsonOfLinearAndConstantSeries) {
  EXPECT_NEAR(pearson({1, 2, 3, 4}, {2, 4, 6, 8}), 1.0, 1e-12);
  EXPECT_NEAR(pearson({1, 2, 3, 4}, {8, 6, 4, 2}), -1.0, 1e-12);
  EXPECT_EQ(pearson({1, 1, 1}, {1, 2, 3}), 0.0);  // a constant correlates with nothing
  EXPECT_EQ(pearson({1}, {2}), 0.0);
  // r of (1,2,3) with (1,3,2): sum dxdy = 1*... = 0.5, sum dx^2 = sum dy^2 = 2.
  EXPECT_NEAR(pearson({1, 2, 3}, {1, 3, 2}), 0.5, 1e-12);
}

TEST(Statistics, LaggedPearsonPairsAShiftedSeries) {
  const std::vector<double> b{0, 1, 0, 2, 0, 3, 0, 1};
  std::vector<double> a(b.size(), 0.0);
  for (std::size_t i = 2; i < a.size(); ++i) a[i] = b[i - 2];  // a lags b by 2
  EXPECT_NEAR(laggedPearson(a, b, 2), 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(laggedPearson(a, b, 6)));  // 2 pairs only
  const BestLag best = bestLag(a, b, 3);
  EXPECT_EQ(best.lag, 2);
  EXPECT_NEAR(best.r, 1.0, 1e-12);
}

TEST(Statistics, BestLagPrefersTheSmallerShiftOnATie) {
  const std::vector<double> flat(10, 1.0);
  EXPECT_EQ(bestLag(flat, flat, 3).lag, 0);
  EXPECT_EQ(bestLag(flat, flat, 3).r, 0.0);
}

TEST(Statistics, TotalVariationSumsEveryMove) {
  EXPECT_EQ(totalVariation({0, 2, 1, 4}), 6.0);
  EXPECT_EQ(totalVariation({5}), 0.0);
  EXPECT_EQ(totalVariation({}), 0.0);
}
