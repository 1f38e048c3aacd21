// A strength-reduction trial's verdict (run/strength_reduction_outcome, docs/method.md §24) on
// series made by hand: a displacement that comes to rest, one that keeps growing at a steady
// speed, a wall that slides or tilts past its limit, and a run stopped by a numerical failure.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contract/run_folder.hpp"
#include "run/strength_reduction_outcome.hpp"

namespace sphwall {
namespace {

namespace r = contract::summary::reduction;

// Samples every 0.1 s from 0 to 4 s.
std::vector<double> times() {
  std::vector<double> t;
  for (int k = 0; k <= 40; ++k) t.push_back(k / 10.0);  // 1.5 exactly at k = 15
  return t;
}

ReductionCriteria criteria() {
  ReductionCriteria c;
  c.spec.factor = 1.3;
  c.spec.reduce_time = 1.5;
  c.spec.ramp_time = 1.0;
  c.criterion.window = 1.0;
  c.criterion.growth_limit = 0.01;
  c.criterion.monitor_points = {{10.0, 4.0}};
  return c;
}

TEST(StrengthReductionOutcome, GrowthOverTheFinalWindow) {
  const auto t = times();
  std::vector<double> steady, resting;
  for (double x : t) {
    steady.push_back(x < 1.5 ? 0.0 : 0.02 * (x - 1.5));  // 2 cm/s from t_r on
    resting.push_back(x < 1.5 ? 0.0 : 0.05 * (1.0 - std::exp(-(x - 1.5) / 0.2)));
  }
  // Steady: 2 cm/s over the last second (3.0 to 4.0 s) is 0.02 m.
  EXPECT_NEAR(growth_over_final_window(t, steady, 1.0), 0.02, 1e-12);
  // Resting: 0.05 (e^{−7.5} − e^{−12.5}) = 2.76e-5 m over the same second.
  EXPECT_NEAR(growth_over_final_window(t, resting, 1.0),
              0.05 * (std::exp(-7.5) - std::exp(-12.5)), 1e-12);
  EXPECT_NEAR(change_since(t, steady, 1.5), 0.05, 1e-12);  // 2.5 s at 2 cm/s

  const auto fails = strength_reduction_outcome(criteria(), t, steady, {}, {}, false);
  EXPECT_TRUE(fails[r::kFailed].get<bool>());
  EXPECT_EQ(fails[r::kDecidedBy], r::decided::kMonitorGrowth);
  EXPECT_NEAR(fails[r::kMonitorGrowth].get<double>(), 0.02, 1e-12);
  EXPECT_NE(fails[r::kDecision].get<std::string>().find("0.02 m over the last 1 s"),
            std::string::npos)
      << fails[r::kDecision];
  const auto stands = strength_reduction_outcome(criteria(), t, resting, {}, {}, false);
  EXPECT_FALSE(stands[r::kFailed].get<bool>());
  EXPECT_EQ(stands[r::kDecidedBy], r::decided::kAtRest);
  EXPECT_FALSE(stands.contains(r::kWallDisplacement));  // no wall
}

// A slide that stops: 0.05 (1 − e^{−(t − t_r)/0.2}) m comes to rest (2.8e-5 m over the last
// second, within the growth limit), but it moved 0.05 (1 − e^{−12.5}) = 0.05 m since t_r: a
// displacement limit of 4 cm fails it, one of 6 cm (or none, 0) lets it stand.
TEST(StrengthReductionOutcome, ASlideThatStopsFailsByTheDisplacementLimit) {
  const auto t = times();
  std::vector<double> slid;
  for (double x : t) slid.push_back(x < 1.5 ? 0.0 : 0.05 * (1.0 - std::exp(-(x - 1.5) / 0.2)));
  ReductionCriteria c = criteria();
  EXPECT_EQ(strength_reduction_outcome(c, t, slid, {}, {}, false)[r::kDecidedBy],
            r::decided::kAtRest);
  c.criterion.displacement_limit = 0.04;
  const auto fails = strength_reduction_outcome(c, t, slid, {}, {}, false);
  EXPECT_TRUE(fails[r::kFailed].get<bool>());
  EXPECT_EQ(fails[r::kDecidedBy], r::decided::kMonitorDisplacement);
  EXPECT_NEAR(fails[r::kMonitorDisplacement].get<double>(), 0.05 * (1.0 - std::exp(-12.5)),
              1e-12);
  EXPECT_EQ(fails[r::kDisplacementLimit].get<double>(), 0.04);
  EXPECT_NE(fails[r::kDecision].get<std::string>().find("since t = 1.5 s (limit 0.04 m)"),
            std::string::npos)
      << fails[r::kDecision];
  c.criterion.displacement_limit = 0.06;
  EXPECT_EQ(strength_reduction_outcome(c, t, slid, {}, {}, false)[r::kDecidedBy],
            r::decided::kAtRest);
}

// A wall of H = 4 m: the sliding limit is 0.01 H = 4 cm since t_r, the tilt limit 1°. A slide
// of 5 cm after t_r fails the trial although the soil comes to rest; the wall's displacement
// before t_r (settling) does not count.
TEST(StrengthReductionOutcome, TheWallsLimitsCountFromTheReduction) {
  const auto t = times();
  std::vector<double> resting(t.size(), 0.0), dx, tilt, tilt_small;
  for (double x : t) {
    dx.push_back(x < 1.5 ? -0.2 * x : -0.3 - 0.02 * (x - 1.5));  // 5 cm after t_r
    tilt.push_back(x < 1.5 ? 0.0 : 0.6 * (x - 1.5));               // 1.5° after t_r
    tilt_small.push_back(0.3 * x);                                 // 0.75° after t_r
  }
  ReductionCriteria c = criteria();
  c.wall_height = 4.0;
  const auto slid = strength_reduction_outcome(c, t, resting, dx, tilt_small, false);
  EXPECT_EQ(slid[r::kDecidedBy], r::decided::kWallSliding);
  EXPECT_NEAR(slid[r::kWallDisplacement].get<double>(), 0.05, 1e-12);
  EXPECT_NEAR(slid[r::kWallSlidingLimit].get<double>(), 0.04, 1e-12);
  std::vector<double> still(t.size(), -0.3);
  const auto tilted = strength_reduction_outcome(c, t, resting, still, tilt, false);
  EXPECT_EQ(tilted[r::kDecidedBy], r::decided::kWallTilting);
  EXPECT_NEAR(tilted[r::kWallTilt].get<double>(), 1.5, 1e-12);
  const auto stands = strength_reduction_outcome(c, t, resting, still, tilt_small, false);
  EXPECT_EQ(stands[r::kDecidedBy], r::decided::kAtRest);
  const auto stopped = strength_reduction_outcome(c, t, resting, still, tilt_small, true);
  EXPECT_TRUE(stopped[r::kFailed].get<bool>());
  EXPECT_EQ(stopped[r::kDecidedBy], r::decided::kNumericalFailure);
}

}  // namespace
}  // namespace sphwall
