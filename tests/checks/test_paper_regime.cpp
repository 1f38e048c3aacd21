// The paper's regime of cases/paper/, by limit equilibrium (checks/design_checks, docs/method.md
// §19, §22–23), from the scenes alone. The criteria are those the geometry was chosen by, before
// any run (the case files' headers): the slope and its wall stand at 1 g with every factor at
// least 1.3; the μ = 0.3 wall reaches its sliding limit on the ramp, between 2.5 g and 3 g; the
// slope itself does not fail at 3 g (F_slope ≥ 1.1), so the wall is loaded by soil at rest,
// not hit by a mass flow. The figures each header states are checked to their printed digits.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "checks/design_checks.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

DesignChecks checks_of(const std::string& name) {
  const Catalogue catalogue;
  const Scene scene = load_scene(testing::source_dir() / "cases" / "paper" / (name + ".toml"), {},
                                 catalogue.parameters());
  EXPECT_EQ(scene.walls.size(), 1u) << name;
  return design_checks(scene, scene.walls.front());
}

const ChecksAtGravity& at(const DesignChecks& d, double g_over_unit) {
  for (const auto& level : d.levels) {
    if (std::abs(level.gravity / d.unit_gravity - g_over_unit) < 1e-9) return level;
  }
  ADD_FAILURE() << "no level at " << g_over_unit << " g";
  return d.design;
}

// The case's header: 1 g F_s = 3.23, F_t = 6.94, F_slope = 6.22; 3 g F_s = 0.993, F_t = 1.40,
// F_slope = 2.77; sliding critical at 2.95 g, reached at t = 2.95 s on the ramp (1 g at 1 s to
// 3 g at 3 s), overturning at 6.05 g, beyond the schedule.
TEST(PaperRegime, TheCentrifugeCaseStandsAtOneGAndReachesItsSlidingLimitOnTheRamp) {
  const DesignChecks d = checks_of("ramp_3g");
  ASSERT_TRUE(d.computed());
  const ChecksAtGravity& one = at(d, 1.0);
  for (const double factor : {one.wall.sliding, one.wall.overturning, one.slope.factor}) {
    EXPECT_GE(factor, 1.3);
  }
  EXPECT_NEAR(one.wall.sliding, 3.23, 0.005);
  EXPECT_NEAR(one.wall.overturning, 6.94, 0.005);
  EXPECT_NEAR(one.slope.factor, 6.22, 0.005);
  ASSERT_TRUE(d.sliding.gravity.has_value());
  const double sliding_g = *d.sliding.gravity / d.unit_gravity;
  EXPECT_GE(sliding_g, 2.5);
  EXPECT_LE(sliding_g, 3.0);
  EXPECT_NEAR(sliding_g, 2.95, 0.005);
  ASSERT_EQ(d.sliding.times.size(), 1u);
  EXPECT_NEAR(d.sliding.times[0], 1.0 + (sliding_g - 1.0), 1e-9);  // g(t) = t g on the ramp
  const ChecksAtGravity& three = at(d, 3.0);
  EXPECT_GE(three.slope.factor, 1.1);
  EXPECT_NEAR(three.slope.factor, 2.77, 0.005);
  EXPECT_NEAR(three.wall.sliding, 0.993, 0.0005);
  EXPECT_NEAR(three.wall.overturning, 1.40, 0.005);
  EXPECT_FALSE(d.slope.gravity.has_value());  // the slope never fails on the schedule
  ASSERT_TRUE(d.overturning.gravity.has_value());
  EXPECT_NEAR(*d.overturning.gravity / d.unit_gravity, 6.05, 0.005);
}

// The friction series changes μ alone: F_s = μ (G + E_v)/E_h (paper eq. 31) scales with μ, so
// its 3 g value is 0.993 × μ/0.3 (headers: 0.662 and 0.331); the overturning and slope factors
// do not move. μ = 0.1 slides at 1.04 g, μ = 0.2 at 1.66 g.
TEST(PaperRegime, TheFrictionSeriesScalesTheSlidingFactorWithMu) {
  const DesignChecks reference = checks_of("ramp_3g");
  for (const auto& [name, mu, critical] :
       {std::tuple{"ramp_3g_mu020", 0.2, 1.66}, std::tuple{"ramp_3g_mu010", 0.1, 1.04}}) {
    SCOPED_TRACE(name);
    const DesignChecks d = checks_of(name);
    EXPECT_NEAR(at(d, 3.0).wall.sliding, at(reference, 3.0).wall.sliding * mu / 0.3, 1e-9);
    EXPECT_DOUBLE_EQ(at(d, 3.0).wall.overturning, at(reference, 3.0).wall.overturning);
    EXPECT_DOUBLE_EQ(at(d, 3.0).slope.factor, at(reference, 3.0).slope.factor);
    ASSERT_TRUE(d.sliding.gravity.has_value());
    EXPECT_NEAR(*d.sliding.gravity / d.unit_gravity, critical, 0.005);
  }
}

// The 1 g case is the centrifuge case's scene held at 1 g: its design level is 1 g, with the
// factors above, and nothing fails on its schedule.
TEST(PaperRegime, TheOneGCaseHasNoCriticalGravityOnItsSchedule) {
  const DesignChecks d = checks_of("at_rest_1g");
  EXPECT_DOUBLE_EQ(d.design_gravity, d.unit_gravity);
  EXPECT_NEAR(d.design.wall.sliding, 3.23, 0.005);
  EXPECT_TRUE(d.sliding.times.empty());
  EXPECT_TRUE(d.overturning.times.empty());
  EXPECT_TRUE(d.slope.times.empty());
}

// The base-width series narrows the same wall, b = 2.0, 1.8, 1.6, 1.4 m (top b/2): at 3 g the
// overturning factor falls 1.40, 1.17, 0.95, 0.76 (headers), so 0.8 b and 0.7 b reach their
// overturning limit on the ramp (2.80 g and 2.17 g) and 0.9 b and b do not (3.84 g, 6.05 g).
// The slope is the same in every case and stands.
TEST(PaperRegime, TheBaseWidthSeriesOverturnsFromEightTenthsOfB) {
  const std::tuple<const char*, double, double> series[] = {{"base_width_100", 1.40, 6.05},
                                                            {"base_width_090", 1.17, 3.84},
                                                            {"base_width_080", 0.95, 2.80},
                                                            {"base_width_070", 0.76, 2.17}};
  double previous = 1e30;
  for (const auto& [name, factor, critical] : series) {
    SCOPED_TRACE(name);
    const DesignChecks d = checks_of(name);
    const double overturning = at(d, 3.0).wall.overturning;
    EXPECT_NEAR(overturning, factor, 0.005);
    EXPECT_LT(overturning, previous);
    previous = overturning;
    ASSERT_TRUE(d.overturning.gravity.has_value());
    EXPECT_NEAR(*d.overturning.gravity / d.unit_gravity, critical, 0.005);
    EXPECT_EQ(d.overturning.times.empty(), critical > 3.0);
    EXPECT_GE(at(d, 3.0).slope.factor, 1.1);
    EXPECT_GE(at(d, 1.0).wall.overturning, 1.3);
  }
}

}  // namespace
}  // namespace sphwall
