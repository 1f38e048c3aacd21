// Sliding, overturning and bearing of a wall block (checks/wall_stability), worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "checks/wall_stability.hpp"

namespace sphwall {
namespace {

constexpr double kG = 9.81;

// A concrete block 0.6 m wide, 1.2 m high (2400 kg/m³: G = 16 951 N/m, x0 = 0.3 m) under a
// horizontal thrust E = 2943 N/m at 1/3 m (Rankine's on 1 m of sand, γ = 17.66 kN/m³, φ = 30°).
TEST(WallStability, RectangularBlockUnderAHorizontalThrust) {
  WallSpec spec;
  spec.height = 1.2, spec.base_width = 0.6, spec.top_width = 0.6, spec.density = 2400.0;
  spec.base_friction = 0.15;
  const WallBlock block = wall_block(spec);
  EXPECT_NEAR(block.mass, 2400.0 * 0.72, 1e-9);
  EXPECT_NEAR(block.centroid_to_toe, 0.3, 1e-12);
  EXPECT_NEAR(block.back_angle, 0.5 * std::numbers::pi, 1e-12);
  ThrustOnWall t;
  t.thrust.horizontal = 2943.0;
  t.thrust.vertical = 0.0;
  t.application_height = 1.0 / 3.0;
  const WallStability s = wall_stability(block, t, kG);
  const double g = 2400.0 * 0.72 * kG;  // 16 951 N/m
  EXPECT_NEAR(s.weight, g, 1e-6);
  EXPECT_NEAR(s.sliding, 0.15 * g / 2943.0, 1e-12);            // 0.864
  EXPECT_NEAR(s.overturning, g * 0.3 / (2943.0 / 3.0), 1e-9);  // 5.18
  // x_R = (G x0 − E z) / G = 0.3 − 981/16 951 = 0.2421 m; e = 0.0579 m ≤ b/6 = 0.1 m;
  // toe pressure (G/b)(1 + 6e/b) = 28 252 × 1.579 = 44 611 Pa, heel 28 252 × 0.421 = 11 893 Pa.
  const double x_r = 0.3 - 2943.0 / 3.0 / g;
  EXPECT_NEAR(s.resultant_from_toe, x_r, 1e-12);
  EXPECT_NEAR(s.eccentricity, 0.3 - x_r, 1e-12);
  EXPECT_TRUE(s.middle_third);
  EXPECT_NEAR(s.toe_pressure, g / 0.6 * (1.0 + 6.0 * (0.3 - x_r) / 0.6), 1e-6);
  EXPECT_NEAR(s.heel_pressure, g / 0.6 * (1.0 - 6.0 * (0.3 - x_r) / 0.6), 1e-6);
  EXPECT_NEAR(s.toe_pressure + s.heel_pressure, 2.0 * g / 0.6, 1e-6);
}

// A base rougher than the soil it stands on slides through the soil (EN 1997-1 §6.5.3: δ ≤ φ'):
// the same block (G = 16 951 N/m, e = 0.0579 m, B' = 0.6 − 2e = 0.4842 m) with μ = 3 on a
// foundation of φ' = 30°, c' = 2 kPa: R_s = G tan 30° + c' B' = 9 787 + 968 = 10 755 N/m, not
// μ G = 50 853 N/m; F_s = 10 755 / 2943 = 3.654. With μ = 0.15 the interface still governs.
TEST(WallStability, OnSoilARoughBaseSlidesThroughTheSoilUnderIt) {
  WallSpec spec;
  spec.height = 1.2, spec.base_width = 0.6, spec.top_width = 0.6, spec.density = 2400.0;
  spec.base_friction = 3.0;
  WallBlock block = wall_block(spec);
  block.soil_under_base = WallBlock::SoilUnderBase{std::tan(std::numbers::pi / 6.0), 2000.0};
  ThrustOnWall t;
  t.thrust.horizontal = 2943.0;
  t.application_height = 1.0 / 3.0;
  const WallStability s = wall_stability(block, t, kG);
  const double g = 2400.0 * 0.72 * kG;
  const double compressed = 0.6 - 2.0 * (0.3 - (0.3 - 2943.0 / 3.0 / g));
  EXPECT_NEAR(compressed, 0.4842, 1e-4);
  const double soil = g * std::tan(std::numbers::pi / 6.0) + 2000.0 * compressed;
  EXPECT_NEAR(soil, 10755.0, 1.0);
  EXPECT_TRUE(s.slides_through_soil);
  EXPECT_NEAR(s.sliding_resistance, soil, 1e-6);
  EXPECT_NEAR(s.sliding, soil / 2943.0, 1e-12);  // 3.654, against μ G / E = 17.3
  block.base_friction = 0.15;
  const WallStability smooth = wall_stability(block, t, kG);
  EXPECT_FALSE(smooth.slides_through_soil);
  EXPECT_NEAR(smooth.sliding, 0.15 * g / 2943.0, 1e-12);
}

TEST(WallStability, OutsideTheMiddleThirdTheHeelLifts) {
  // The same block under 4 × the thrust: x_R = 0.3 − 4 × 981/16 951 = 0.0685 m < b/3 = 0.2 m,
  // the heel lifts and the toe carries 2G/(3 x_R) over 3 x_R; F_t = 5.18 / 4 = 1.30.
  WallSpec spec;
  spec.height = 1.2, spec.base_width = 0.6, spec.top_width = 0.6, spec.density = 2400.0;
  spec.base_friction = 0.15;
  ThrustOnWall t;
  t.thrust.horizontal = 4.0 * 2943.0;
  t.application_height = 1.0 / 3.0;
  const WallStability s = wall_stability(wall_block(spec), t, kG);
  const double g = 2400.0 * 0.72 * kG;
  const double x_r = 0.3 - 4.0 * 2943.0 / 3.0 / g;
  EXPECT_FALSE(s.middle_third);
  EXPECT_NEAR(s.toe_pressure, 2.0 * g / (3.0 * x_r), 1e-6);
  EXPECT_DOUBLE_EQ(s.heel_pressure, 0.0);
  EXPECT_NEAR(s.overturning, g * 0.3 / (4.0 * 2943.0 / 3.0), 1e-9);
}

TEST(WallStability, BatteredBackCarriesTheThrustsVerticalPart) {
  // Paper eq. 31 with a battered back: b = 4.5 m, top 2.25 m, H = 4 m (α = atan(4/2.25)); a
  // thrust normal to the back (δ = 0) of E = 100 kN/m at z = 1 m: E_h = E sin α, E_v = E cos α,
  // acting b − z cot α from the toe. G = 2400 × 13.5 × g; its centroid lies 1.75 m from the toe.
  WallSpec spec;
  spec.height = 4.0, spec.base_width = 4.5, spec.top_width = 2.25, spec.density = 2400.0;
  spec.base_friction = 0.3;
  const WallBlock block = wall_block(spec);
  const double alpha = std::atan2(4.0, 2.25);
  EXPECT_NEAR(block.back_angle, alpha, 1e-12);
  EXPECT_NEAR(block.centroid_to_toe, 1.75, 1e-12);
  ThrustOnWall t;
  t.thrust.horizontal = 1e5 * std::sin(alpha);
  t.thrust.vertical = 1e5 * std::cos(alpha);
  t.application_height = 1.0;
  const WallStability s = wall_stability(block, t, kG);
  const double g = 2400.0 * 13.5 * kG;
  EXPECT_NEAR(s.sliding, 0.3 * (g + 1e5 * std::cos(alpha)) / (1e5 * std::sin(alpha)), 1e-12);
  EXPECT_NEAR(s.overturning,
              (g * 1.75 + 1e5 * std::cos(alpha) * (4.5 - 1.0 / std::tan(alpha))) /
                  (1e5 * std::sin(alpha) * 1.0),
              1e-9);
}

}  // namespace
}  // namespace sphwall
