// Strength-reduction trials (docs/method.md §24) on the anchors of cases/fos/: two trials that
// bracket the factor of safety inside the band the reference allows, each decided by the
// monitored crest's displacement over the final window.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "contract/run_folder.hpp"
#include "run_command.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace reduction = contract::summary::reduction;

nlohmann::json trial(const std::string& scene, double factor) {
  return testing::run_to_summary(testing::source_dir() / "cases" / "fos" / scene,
                                 fmt::format("fos_{}_{}", scene, factor),
                                 fmt::format("--set fos.factor={}", factor))
      [contract::summary::kStrengthReduction];
}

// Griffiths & Lane (1999), example 1: FoS 1.4 by finite-element strength reduction. Within 5 %:
// the slope must stand at F = 1.33 and fail at F = 1.47, so that the search's factor lies in
// 1.4 ± 5 %. At the case's dx = 0.5 m (1,000 particles; H/dx = 20) and C = 0.8; measured at this
// dx: stands at 1.3827 (the crest moves 9.9 mm over the last second, limit 10 mm), fails at
// 1.3950 (13.2 mm); at C = 0.2 the same bracket.
TEST(StrengthReductionCases, GriffithsAndLaneSlopeStandsAndFailsAroundOnePointFour) {
  const auto stands = trial("griffiths_lane_slope.toml", 1.33);
  EXPECT_FALSE(stands[reduction::kFailed].get<bool>()) << stands[reduction::kDecision];
  EXPECT_EQ(stands[reduction::kDecidedBy], reduction::decided::kAtRest);
  const auto fails = trial("griffiths_lane_slope.toml", 1.47);
  EXPECT_TRUE(fails[reduction::kFailed].get<bool>()) << fails[reduction::kDecision];
  EXPECT_EQ(fails[reduction::kDecidedBy], reduction::decided::kMonitorGrowth);
  // Failing, the crest keeps moving: more than ten times the growth limit over the run.
  EXPECT_GT(fails[reduction::kMonitorDisplacement].get<double>(),
            10.0 * fails[reduction::kGrowthLimit].get<double>());
}

// A vertical cut H = 4 m in clay (φ = 0, c = 30 kPa, γ = 19.62 kN/m³). Taylor's toe circle
// gives H_c = 3.83 c/γ, F = 3.83 c/(γH) = 1.464 (Taylor 1948); finite-element limit analysis
// brackets it at 3.7752–3.7776 c/γ, F = 1.443 (Kammoun et al. 2010). Within 5 % of Taylor's
// factor: the cut must stand at F = 1.39 and fail at F = 1.537. Measured at the case's
// dx = 0.2 m (H/dx = 20) and C = 0.8: stands at 1.4815 (5.3 mm over the last second, limit
// 10 mm), fails at 1.5 (85 mm, beyond the displacement limit); at C = 0.2 the same bracket.
// With the artificial stress on (docs/method.md §24) it failed at 1.311.
TEST(StrengthReductionCases, VerticalCutFactorIsWithinFivePercentOfTaylors) {
  const auto stands = trial("vertical_cut.toml", 1.39);
  EXPECT_FALSE(stands[reduction::kFailed].get<bool>()) << stands[reduction::kDecision];
  EXPECT_EQ(stands[reduction::kDecidedBy], reduction::decided::kAtRest);
  // Failing, the cut slides more than 0.02 H = 8 cm (the case's displacement_limit), whether
  // or not it still moves at the end.
  const auto fails = trial("vertical_cut.toml", 1.537);
  EXPECT_TRUE(fails[reduction::kFailed].get<bool>()) << fails[reduction::kDecision];
  EXPECT_GT(fails[reduction::kMonitorDisplacement].get<double>(), 0.08);
}

}  // namespace
}  // namespace sphwall
