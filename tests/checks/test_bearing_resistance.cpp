// Bearing resistance of a strip under a wall's base, EN 1997-1 Annex D (docs/method.md §22c,
// eq. 22c.1-22c.2). The factors are Annex D's tabulated values (as in Bond & Harris 2008 and
// the Eurocode 7 designers' guide: φ 30°: N_q 18.40, N_c 30.14, N_γ 20.09; φ 35°: 33.30, 46.12,
// 45.23); the undrained strip is Prandtl's (2 + π) c = 5.142 c; the loaded cases are by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "checks/bearing_resistance.hpp"

namespace sphwall {
namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

TEST(BearingResistance, AnnexDFactorsMatchTheTabulatedValues) {
  const BearingFactors f30 = bearing_factors(rad(30.0));
  EXPECT_NEAR(f30.n_q, 18.40, 0.005);
  EXPECT_NEAR(f30.n_c, 30.14, 0.005);
  EXPECT_NEAR(f30.n_gamma, 20.09, 0.005);
  const BearingFactors f35 = bearing_factors(rad(35.0));
  EXPECT_NEAR(f35.n_q, 33.30, 0.005);
  EXPECT_NEAR(f35.n_c, 46.12, 0.005);
  EXPECT_NEAR(f35.n_gamma, 45.23, 0.005);
}

WallStability centred_load(double v, double h, double e = 0.0) {
  WallStability w;
  w.base_normal = v;
  w.base_shear = h;
  w.eccentricity = e;
  return w;
}

// Undrained, central and vertical: Prandtl's 5.142 c B; with q = γ D beside it, + q B.
TEST(BearingResistance, UndrainedCentralStripIsPrandtls) {
  FoundationSoil clay{"clay", 0.0, 20e3, 1800.0, 0.0};
  const auto r = bearing_resistance(2.0, centred_load(100e3, 0.0), clay, 9.81);
  EXPECT_FALSE(r.drained);
  EXPECT_NEAR(r.resistance, (2.0 + std::numbers::pi) * 20e3 * 2.0, 1e-6);
  EXPECT_NEAR(r.factor, r.resistance / 100e3, 1e-12);
  clay.overburden_depth = 1.0;
  EXPECT_NEAR(bearing_resistance(2.0, centred_load(100e3, 0.0), clay, 9.81).resistance,
              (2.0 + std::numbers::pi) * 20e3 * 2.0 + 1800.0 * 9.81 * 1.0 * 2.0, 1e-6);
}

// Undrained with H = ½ A' c and e = 0.25 m on B = 2 m: B' = 1.5 m,
// i_c = ½ (1 + √(1 − 0.5)) = 0.853553, R = 1.5 · 5.141593 · 20e3 · 0.853553 = 131,658.7 N/m.
TEST(BearingResistance, UndrainedWithInclinationAndEccentricityByHand) {
  const FoundationSoil clay{"clay", 0.0, 20e3, 1800.0, 0.0};
  const auto r = bearing_resistance(2.0, centred_load(100e3, 0.5 * 1.5 * 20e3, -0.25), clay, 9.81);
  EXPECT_NEAR(r.effective_width, 1.5, 1e-12);
  EXPECT_NEAR(r.i_c, 0.853553, 1e-6);
  EXPECT_NEAR(r.resistance, 131658.7, 0.1);
}

// Drained sand, φ 30°, c 0, γ = 18 kN/m³ (ρ 1834.86 at g 9.81), B = 3 m, q = 0, V = 500 kN/m,
// H = 100 kN/m, e = 0.3 m: B' = 2.4 m, 1 − H/V = 0.8, i_γ = 0.512, R = ½ · 18e3 · 2.4² · 20.09 ·
// 0.512 = 533.3 kN/m; i_q = 0.64, i_c = 0.64 − 0.36/(30.14 tan 30°) = 0.61931.
TEST(BearingResistance, DrainedSandByHand) {
  const FoundationSoil sand{"sand", rad(30.0), 0.0, 18e3 / 9.81, 0.0};
  const auto r = bearing_resistance(3.0, centred_load(500e3, 100e3, 0.3), sand, 9.81);
  EXPECT_TRUE(r.drained);
  EXPECT_NEAR(r.effective_width, 2.4, 1e-12);
  EXPECT_NEAR(r.i_q, 0.64, 1e-12);
  EXPECT_NEAR(r.i_gamma, 0.512, 1e-12);
  EXPECT_NEAR(r.i_c, 0.61931, 1e-5);
  EXPECT_NEAR(r.resistance, 533310.0, 50.0);  // N_γ = 2 (18.401 − 1) tan 30° = 20.093
  EXPECT_NEAR(r.factor, r.resistance / 500e3, 1e-12);
  // The resultant outside the base carries nothing.
  EXPECT_EQ(bearing_resistance(3.0, centred_load(500e3, 100e3, 1.6), sand, 9.81).resistance, 0.0);
}

}  // namespace
}  // namespace sphwall
