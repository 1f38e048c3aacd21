// The gravity at which a factor falls to 1, and when a schedule reaches it
// (checks/critical_gravity).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "checks/critical_gravity.hpp"
#include "checks/earth_pressure_coefficients.hpp"

namespace sphwall {
namespace {

TEST(CriticalGravity, CohesiveBackfillSlidesTheWallAtAGravityFoundByHand) {
  // A smooth vertical wall of mass m (kg/m) on a base of friction μ holding H of cohesive soil
  // (φ = 30°, c): Rankine's thrust ½K_aρg(H − z_c)² with z_c = 2c/(ρgu), u = √K_a. F_s =
  // μmg / E = 1 when (H − z_c)u = √(2μm/ρ), i.e. z_c = H − √(2μm/ρ)/u and g = 2c/(ρuz_c).
  const double rho = 1800.0, c = 5e3, h = 4.0, m = 6000.0, mu = 0.3;
  const double u = std::sqrt(rankine_ka(std::numbers::pi / 6.0));
  const double expected = 2.0 * c / (rho * u * (h - std::sqrt(2.0 * mu * m / rho) / u));
  const auto factor = [&](double g) {
    const double e = rankine_active_thrust(rho * g, h, std::numbers::pi / 6.0, c);
    return e > 0.0 ? mu * m * g / e : std::numeric_limits<double>::infinity();
  };
  ASSERT_NEAR(factor(expected), 1.0, 1e-9);
  const CriticalGravity found = critical_gravity(factor, 0.5, 200.0);
  ASSERT_TRUE(found.gravity);
  EXPECT_NEAR(*found.gravity / expected, 1.0, 1e-5);
}

TEST(CriticalGravity, NoneWhenTheFactorNeverCrossesOne) {
  const auto above = critical_gravity([](double) { return 1.5; }, 0.5, 200.0);
  EXPECT_FALSE(above.gravity);
  EXPECT_NE(above.note.find("at least 1 up to"), std::string::npos) << above.note;
  const auto below = critical_gravity([](double) { return 0.8; }, 0.5, 200.0);
  EXPECT_FALSE(below.gravity);
  EXPECT_NE(below.note.find("below 1 already"), std::string::npos) << below.note;
}

TEST(CriticalGravity, TimesTheScheduleReachesIt) {
  // 1 g until 1 s, up to 3 g at 3 s (cases/slope_failure/ramp_3g.toml): 2 g at 2 s; 1 g from the start;
  // 3.5 g never; a schedule that rises, falls and rises again reaches 2 g twice.
  const GravitySchedule ramp{9.81, {{0.0, 1.0}, {1.0, 1.0}, {3.0, 3.0}}};
  ASSERT_EQ(times_reaching(ramp, 2.0 * 9.81, 6.0).size(), 1u);
  EXPECT_NEAR(times_reaching(ramp, 2.0 * 9.81, 6.0)[0], 2.0, 1e-12);
  EXPECT_EQ(times_reaching(ramp, 9.81, 6.0), std::vector<double>{0.0});
  EXPECT_TRUE(times_reaching(ramp, 3.5 * 9.81, 6.0).empty());
  EXPECT_TRUE(times_reaching(ramp, 2.0 * 9.81, 1.5).empty());  // the run ends at 1.5 s
  const GravitySchedule twice{10.0, {{0.0, 1.0}, {1.0, 3.0}, {2.0, 1.0}, {4.0, 3.0}}};
  const auto t = times_reaching(twice, 20.0, 10.0);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0], 0.5, 1e-12);
  EXPECT_NEAR(t[1], 3.0, 1e-12);
}

}  // namespace
}  // namespace sphwall
