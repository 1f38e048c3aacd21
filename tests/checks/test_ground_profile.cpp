// The ground profile from soil polygons (checks/ground_profile): upper and lower envelopes, gaps,
// and surcharges on a stretch.
#include <gtest/gtest.h>

#include "checks/ground_profile.hpp"

namespace sphwall {
namespace {

void expect_points(const GroundLine& line, const std::vector<Vec2>& expected) {
  ASSERT_EQ(line.points.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR((line.points[k] - expected[k]).norm(), 0.0, 1e-12) << k;
  }
}

TEST(GroundProfile, SlopeFailureCaseSlopeBehindItsWall) {
  // cases/slope_failure/ramp_3g.toml's soil: back → heel → up the wall's back → bench → face → crest.
  const std::vector<Vec2> slope{{0.0, 0.0},  {12.8, 0.0},    {15.05, 4.0},
                                {10.8, 4.0}, {7.1603, 14.0}, {0.0, 14.0}};
  const ProfileOrGap p = soil_envelope({slope}, 0.0, 15.05);
  ASSERT_TRUE(p.profile);
  expect_points(p.profile->surface, {{0.0, 14.0}, {7.1603, 14.0}, {10.8, 4.0}, {15.05, 4.0}});
  expect_points(p.profile->floor, {{0.0, 0.0}, {12.8, 0.0}, {15.05, 4.0}});
  EXPECT_NEAR(p.profile->surface.at(9.0), 4.0 + 10.0 * (10.8 - 9.0) / (10.8 - 7.1603), 1e-12);
}

TEST(GroundProfile, TwoRegionsGiveTheirUnionsEnvelopes) {
  // A layer 0–2 m over 0–10 m and a mound 2–5 m over 2–6 m peaking at x = 4: the surface rises
  // over the mound; a vertical face where a second block stands on the layer's end.
  const std::vector<Vec2> layer{{0.0, 0.0}, {10.0, 0.0}, {10.0, 2.0}, {0.0, 2.0}};
  const std::vector<Vec2> mound{{2.0, 2.0}, {6.0, 2.0}, {4.0, 5.0}};
  const std::vector<Vec2> block{{8.0, 2.0}, {10.0, 2.0}, {10.0, 3.0}, {8.0, 3.0}};
  const ProfileOrGap p = soil_envelope({layer, mound, block}, 0.0, 10.0);
  ASSERT_TRUE(p.profile);
  expect_points(
      p.profile->surface,
      {{0.0, 2.0}, {2.0, 2.0}, {4.0, 5.0}, {6.0, 2.0}, {8.0, 2.0}, {8.0, 3.0}, {10.0, 3.0}});
  EXPECT_DOUBLE_EQ(p.profile->surface.at(8.0, -1), 2.0);  // the step's two sides
  EXPECT_DOUBLE_EQ(p.profile->surface.at(8.0, +1), 3.0);
  expect_points(p.profile->floor, {{0.0, 0.0}, {10.0, 0.0}});
}

TEST(GroundProfile, AGapIsNamedNotBridged) {
  const std::vector<Vec2> a{{0.0, 0.0}, {3.0, 0.0}, {3.0, 1.0}, {0.0, 1.0}};
  const std::vector<Vec2> b{{4.0, 0.0}, {6.0, 0.0}, {6.0, 1.0}, {4.0, 1.0}};
  const ProfileOrGap p = soil_envelope({a, b}, 0.0, 6.0);
  EXPECT_FALSE(p.profile);
  ASSERT_TRUE(p.gap);
  EXPECT_DOUBLE_EQ(p.gap->x, 3.0);
}

TEST(GroundProfile, SurchargeOnAStretch) {
  // 10 kPa over x ∈ [2, 6] and 20 kPa over [5, 7], on the plan stretch [3, 8] (given either
  // way round): 10 × 3 + 20 × 2 = 70 kN/m, its resultant at (30 × 4.5 + 40 × 6) / 70 = 5.357 m.
  const std::vector<SurchargeLoad> loads{{"a", 10e3, 2.0, 6.0}, {"b", 20e3, 5.0, 7.0}};
  const SurchargeResultant r = surcharge_on(loads, 8.0, 3.0);
  EXPECT_NEAR(r.force, 70e3, 1e-9);
  EXPECT_NEAR(r.x, (30e3 * 4.5 + 40e3 * 6.0) / 70e3, 1e-12);
  EXPECT_DOUBLE_EQ(surcharge_on(loads, 8.0, 9.0).force, 0.0);
}

TEST(GroundProfile, PositionsAlongALine) {
  GroundLine line{{{0.0, 3.0}, {4.0, 3.0}, {4.0, 0.0}}};  // level, then a vertical face
  EXPECT_DOUBLE_EQ(line.length(), 7.0);
  EXPECT_NEAR((line.point_along(5.5) - Vec2(4.0, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(line.position_of({4.0, 1.5}), 5.5, 1e-12);
  EXPECT_NEAR(line.position_of({2.0, 3.2}), 2.0, 1e-12);
}

}  // namespace
}  // namespace sphwall
