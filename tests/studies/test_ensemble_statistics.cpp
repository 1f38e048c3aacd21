// The statistics of an ensemble's quantity against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "contract/run_folder.hpp"
#include "studies/ensemble_statistics.hpp"

namespace sphwall {
namespace {

namespace verdict = contract::study::ensemble::verdict;

TEST(EnsembleStatistics, OneToFourByHand) {
  // mean 10/4 = 2.5; squared deviations 2.25 + 0.25 + 0.25 + 2.25 = 5; s = √(5/3) = 1.2910.
  const auto s = ensemble_statistics({3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  ASSERT_TRUE(s.std);
  EXPECT_NEAR(*s.std, 1.2910, 5e-5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  ASSERT_TRUE(s.relative_spread);
  EXPECT_NEAR(*s.relative_spread, 1.2910 / 2.5, 5e-5);  // 52 %
  EXPECT_EQ(s.verdict, verdict::kChaotic);
}

TEST(EnsembleStatistics, TenPercentDecides) {
  // 9, 11: mean 10, s = √2 = 1.414 (14 %): chaotic. 9.9, 10.1: s = 0.1414 (1.4 %): reproducible.
  EXPECT_EQ(ensemble_statistics({9.0, 11.0}).verdict, verdict::kChaotic);
  EXPECT_EQ(ensemble_statistics({9.9, 10.1}).verdict, verdict::kReproducible);
  // The sign of the mean does not matter: std / |mean|.
  const auto negative = ensemble_statistics({-9.9, -10.1});
  EXPECT_NEAR(*negative.relative_spread, std::sqrt(0.02) / 10.0, 1e-12);
  EXPECT_EQ(negative.verdict, verdict::kReproducible);
}

// An onset two seeds of five show (the case's tilt at 3.0 g, docs/validation.md, "Paper cases") is
// chaotic though the two agree: whether it happens at all depends on round-off.
TEST(EnsembleStatistics, AQuantityOnlySomeRunsHaveIsChaotic) {
  const EnsembleStatistics two_of_five = ensemble_statistics({3.0, 3.0}, 5);
  EXPECT_EQ(two_of_five.count, 2u);
  EXPECT_DOUBLE_EQ(*two_of_five.relative_spread, 0.0);
  EXPECT_EQ(two_of_five.verdict, contract::study::ensemble::verdict::kChaotic);
  EXPECT_EQ(ensemble_statistics({3.0, 3.0}, 2).verdict,
            contract::study::ensemble::verdict::kReproducible);
}

TEST(EnsembleStatistics, RoundOffSmallSpreadOnALargeMean) {
  // 1e8 ± 1e-4: a one-pass Σv² − n·mean² would return 0 or noise; two passes keep s = 1e-4.
  const auto s = ensemble_statistics({1e8 - 1e-4, 1e8 + 1e-4});
  // Each value is held to 7.5e-9 (half an ulp at 1e8), so s to about 1e-8.
  EXPECT_NEAR(*s.std, std::sqrt(2.0) * 1e-4, 2e-8);
}

TEST(EnsembleStatistics, OneValueHasNoSpreadAndAZeroMeanNoRelativeOne) {
  const auto one = ensemble_statistics({5.0});
  EXPECT_FALSE(one.std);
  EXPECT_EQ(one.verdict, verdict::kUndetermined);
  const auto zero = ensemble_statistics({-1.0, 1.0});
  EXPECT_FALSE(zero.relative_spread);
  EXPECT_EQ(zero.verdict, verdict::kChaotic);
  EXPECT_EQ(ensemble_statistics({0.0, 0.0}).verdict, verdict::kReproducible);
}

}  // namespace
}  // namespace sphwall
