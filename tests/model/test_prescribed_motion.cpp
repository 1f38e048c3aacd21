// A body moved by the user (docs/method.md §11a, eq. 11a.1): its velocities from the histories,
// by rigid-body kinematics, and where a motion leaves the domain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/bodies/prescribed_motion.hpp"

namespace sphwall {
namespace {

// Rotating forward (clockwise) at 10°/s about a pivot 1 m below and 0.5 m behind the centre of
// mass: Ω = −10π/180 rad/s and V = Ω ẑ × (x_c − x_p) = Ω (−1.0, 0.5) = (0.17453, −0.08727) m/s.
TEST(PrescribedMotion, RotationAboutThePivotMovesTheCentreByTheLeverArm) {
  PrescribedMotion m{{{0.0, 0.0}}, {{0.0, 0.0}}, {{0.0, 10.0}}, Vec2(-0.5, -1.0)};
  RigidBody body;
  m.move(0.3, body);
  const double omega = -10.0 * std::numbers::pi / 180.0;
  EXPECT_DOUBLE_EQ(body.angular_velocity, omega);
  EXPECT_NEAR(body.velocity.x(), 0.174533, 1e-6);
  EXPECT_NEAR(body.velocity.y(), -0.087266, 1e-6);
  // The pivot itself stands still: V + Ω ẑ × (x_p − x_c) = 0.
  EXPECT_NEAR(body.velocity_at(body.to_world(Vec2(-0.5, -1.0))).norm(), 0.0, 1e-12);
}

// The histories are piecewise linear and held past their last point.
TEST(PrescribedMotion, HistoriesArePiecewiseLinearAndHeld) {
  PrescribedMotion m{{{0.0, 0.0}, {2.0, 0.004}}, {{0.0, -0.001}}, {{0.0, 0.0}}, Vec2::Zero()};
  EXPECT_DOUBLE_EQ(m.pivot_velocity(0.5).x(), 0.001);
  EXPECT_DOUBLE_EQ(m.pivot_velocity(5.0).x(), 0.004);
  EXPECT_DOUBLE_EQ(m.pivot_velocity(5.0).y(), -0.001);
}

// A unit square at 1 m/s to the right in a box reaching x = 3 leaves it when its right side
// passes 3: at t = 2 s, found within one of the 4,000 steps over 0-4 s.
TEST(PrescribedMotion, FindsWhereTheOutlineLeavesTheDomain) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const PrescribedMotion m{{{0.0, 1.0}}, {{0.0, 0.0}}, {{0.0, 0.0}}, Vec2::Zero()};
  const auto exit = first_exit(square, Vec2(0, 0), m, Vec2(-0.5, -0.5), Vec2(3.0, 2.0), 0.0, 4.0);
  ASSERT_TRUE(exit.has_value());
  EXPECT_NEAR(exit->time, 2.0, 0.001 + 1e-9);
  EXPECT_GT(exit->point.x(), 3.0);
  // Turning forward (clockwise) at 90°/s about the origin, the corner (1, 0) reaches y = −0.5
  // after 30° of turn, at t = 1/3 s, before any other corner leaves.
  const PrescribedMotion turn{{{0.0, 0.0}}, {{0.0, 0.0}}, {{0.0, 90.0}}, Vec2::Zero()};
  const auto turned =
      first_exit(square, Vec2(0, 0), turn, Vec2(-0.5, -0.5), Vec2(3.0, 2.0), 0.0, 1.0);
  ASSERT_TRUE(turned.has_value());
  EXPECT_NEAR(turned->time, 1.0 / 3.0, 0.0003);
  EXPECT_NEAR(turned->point.x(), std::cos(M_PI / 6.0), 0.001);
  // Staying put leaves nothing.
  const PrescribedMotion still{{{0.0, 0.0}}, {{0.0, 0.0}}, {{0.0, 0.0}}, Vec2::Zero()};
  EXPECT_FALSE(first_exit(square, Vec2(0, 0), still, Vec2(-0.5, -0.5), Vec2(3, 2), 0, 4));
}

}  // namespace
}  // namespace sphwall
