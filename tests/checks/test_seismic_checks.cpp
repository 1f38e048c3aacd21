// The seismic checks (docs/method.md §28): Mononobe–Okabe's K_AE against the closed form worked
// by hand, the trial wedge under pseudo-static inertia against it, and Newmark's sliding block
// against a motion integrated by hand and against a fine-step integration done here.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "checks/earth_pressure_coefficients.hpp"
#include "checks/newmark_sliding.hpp"
#include "checks/seismic_checks.hpp"
#include "checks/trial_wedge.hpp"

namespace sphwall {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.81;

// φ = 35°, δ = 17.5°, a vertical back, level backfill, k_v = 0. Worked by hand from eq. 28.1
// (Eurocode 8-5 eq. E.2): at k_h = 0, θ = 0 and K_A = cos²35° / (cos 17.5° (1 +
// √(sin 52.5° sin 35° / cos 17.5°))²) = 0.6710 / (0.9537 × 2.8588) = 0.2461, Coulomb's; at
// k_h = 0.2, θ = 11.31° and K_AE = cos² 23.69° / (cos 11.31° cos 28.81° (1 + √(sin 52.5°
// sin 23.69° / cos 28.81°))²) = 0.8384 / (0.9806 × 0.8762 × 2.5703) = 0.3796: 0.246 and 0.380
// to the three digits design examples quote them.
TEST(MononobeOkabe, TheWorkedExampleAtRestAndUnderShaking) {
  const auto static_k = mononobe_okabe_kae(35 * kDeg, 17.5 * kDeg, 90 * kDeg, 0.0, 0.0, 0.0);
  ASSERT_TRUE(static_k.ka) << static_k.message;
  EXPECT_NEAR(*static_k.ka, 0.246, 5e-4);
  const auto coulomb = coulomb_ka(35 * kDeg, 17.5 * kDeg, 90 * kDeg, 0.0);
  EXPECT_NEAR(*static_k.ka, *coulomb.ka, 1e-14);  // no shaking: Coulomb's exactly
  const auto shaken = mononobe_okabe_kae(35 * kDeg, 17.5 * kDeg, 90 * kDeg, 0.0, 0.2, 0.0);
  ASSERT_TRUE(shaken.ka) << shaken.message;
  EXPECT_NEAR(*shaken.ka, 0.380, 5e-4);
  // A shaking so strong that φ − β − θ < 0: no solution, said why.
  const auto flows = mononobe_okabe_kae(35 * kDeg, 17.5 * kDeg, 90 * kDeg, 20 * kDeg, 0.4, 0.0);
  EXPECT_FALSE(flows.ka);
  EXPECT_NE(flows.message.find("no wedge is held"), std::string::npos);
}

// The trial wedge with k_h W and k_v W on its soil, on planar backfills where Mononobe–Okabe
// is exact: its largest thrust is ½ K_AE (1 − k_v) γ H² to 1e-6.
TEST(MononobeOkabe, TheTrialWedgeUnderInertiaIsTheClosedFormOnPlanarBackfills) {
  struct Case {
    double phi, delta, alpha, beta, kh, kv;
  };
  for (const Case c : {Case{35, 17.5, 90, 0, 0.2, 0.0}, Case{30, 20, 90, 10, 0.15, 0.05},
                       Case{35, 0, 80, 5, 0.3, -0.1}, Case{40, 26.7, 95, 15, 0.1, 0.0}}) {
    WedgeProblem p;
    const double h = 6.0;
    p.heel = {0.0, 0.0};
    p.contact_top = {h / std::tan(c.alpha * kDeg), h};
    p.surface = {p.contact_top,
                 p.contact_top + Vec2(-300.0, 300.0 * std::tan(c.beta * kDeg))};
    p.soil = {1800.0, c.phi * kDeg, 0.0};
    p.wall_friction = c.delta * kDeg;
    p.seismic_horizontal = c.kh;
    p.seismic_vertical = c.kv;
    const ActiveThrust t = active_thrust(p, kG);
    ASSERT_TRUE(t.found);
    const auto k = mononobe_okabe_kae(c.phi * kDeg, c.delta * kDeg, c.alpha * kDeg,
                                      c.beta * kDeg, c.kh, c.kv);
    ASSERT_TRUE(k.ka) << k.message;
    const double closed = 0.5 * *k.ka * (1.0 - c.kv) * 1800.0 * kG * h * h;
    EXPECT_NEAR(t.thrust / closed, 1.0, 1e-6) << c.phi << " " << c.kh << " " << c.kv;
  }
}

// A pulse worked by hand: a = A for 0 ≤ t ≤ T, then 0 (a drop over δ = 1e-6 s). The block
// slides from t = 0 with dv/dt = A − a_y to v = (A − a_y) T, then slows at a_y and stops
// (A − a_y) T / a_y later: d = ½ (A − a_y) T² A / a_y. A = 3, a_y = 1, T = 0.5: d = 0.75 m.
TEST(NewmarkSliding, ARectangularPulseWorkedByHand) {
  const std::vector<double> times{0.0, 0.5, 0.5 + 1e-6, 5.0};
  // Set element by element: Debian 12's g++ 12.2 at -O3 -march=native compiled the braced
  // list {3.0, 3.0, 0.0, 0.0} in this function into a broadcast of 3.0 to all four (seen in
  // its object code: vpbroadcastq of 3.0, stored to the whole array).
  std::vector<double> pulse(4, 0.0);
  pulse[0] = pulse[1] = 3.0;
  const NewmarkResult r = newmark_sliding(times, pulse, 1.0);
  EXPECT_NEAR(r.displacement, 0.75, 1e-5);
  EXPECT_NEAR(r.peak_velocity, 1.0, 1e-5);
  ASSERT_EQ(r.history.size(), 4u);
  EXPECT_NEAR(r.history[1], 0.5 * 2.0 * 0.25, 1e-12);  // ½ (A − a_y) T² at T
}

// A sine of amplitude 0.3 g at 2 Hz, three cycles, against a_y = 0.15 g, sampled at 200 Hz:
// the exact integration of the linear interpolant against a semi-implicit integration of the
// same interpolant with 4e6 steps (its error O(dt) ≈ 1e-7 relative).
TEST(NewmarkSliding, ASineAgainstAFineStepIntegration) {
  std::vector<double> t, a;
  for (int k = 0; k <= 300; ++k) {
    t.push_back(k / 200.0);
    a.push_back(0.3 * kG * std::sin(2.0 * std::numbers::pi * 2.0 * t.back()));
  }
  const double yield = 0.15 * kG;
  const NewmarkResult r = newmark_sliding(t, a, yield);
  const int steps = 4'000'000;
  const double dt = t.back() / steps;
  double v = 0.0, d = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double time = (n + 0.5) * dt;
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(time * 200.0), 299);
    const double at = a[k] + (a[k + 1] - a[k]) * (time - t[k]) * 200.0;
    v = std::max(0.0, v + (v > 0.0 || at > yield ? at - yield : 0.0) * dt);
    d += v * dt;
  }
  ASSERT_GT(d, 0.01);
  EXPECT_NEAR(r.displacement / d, 1.0, 1e-4);
  // Below the yield acceleration the block never slides.
  EXPECT_EQ(newmark_sliding(t, a, 0.31 * kG).displacement, 0.0);
}

// Eq. 28.4 by hand: V = 0.5 m/s, A = 3 m/s², a_y = 1.5 m/s²: 0.087 × 0.25 / 3 × 16 = 0.116 m.
TEST(NewmarkSliding, RichardsElmsByHand) {
  EXPECT_NEAR(richards_elms_displacement(3.0, 0.5, 1.5), 0.116, 1e-12);
  EXPECT_EQ(richards_elms_displacement(3.0, 0.5, 3.0), 0.0);
}

// A block wall 3 m wide and h high of 2400 kg/m³ on μ = 0.6 behind level dry sand (φ = 35°,
// 1800 kg/m³, δ = 0, a vertical back), and a tapered sine of 0.5 g at 2 Hz, three cycles.
RetainedGround block_wall_behind_level_sand(double h) {
  RetainedGround ground;
  ground.wedge.heel = {0.0, 0.0};
  ground.wedge.contact_top = {0.0, h};
  ground.wedge.surface = {{0.0, h}, {-300.0, h}};
  ground.wedge.soil = {1800.0, 35 * kDeg, 0.0};
  ground.planar_backfill = true;
  ground.wall = {.base_width = 3.0, .back_angle = 90 * kDeg, .mass = 2400.0 * 3.0 * h,
                 .centroid_to_toe = 1.5, .base_friction = 0.6, .centroid_height = 0.5 * h};
  return ground;
}

GroundMotion tapered_sine() {
  GroundMotion motion;
  motion.peak = 0.5 * kG;
  motion.frequency = 2.0;
  motion.cycles = 3.0;
  motion.taper_cycles = 1.0;
  return motion;
}

// A smooth vertical back 6 m high over level sand (φ = 35°, δ = 0, γ = 1800 × 9.81 N/m³) and a
// block wall 3 m × 6 m of 2400 kg/m³ on μ = 0.6: at the yield coefficient the base's friction
// just holds the wall's inertia and the Mononobe–Okabe thrust, μ G = k_y G + ½ K_AE(k_y) γ H²
// (eq. 28.5 with E_v = 0; K_AE from eq. 28.1). Between 0.2 and 0.4 by hand (at 0.2: 208 kN/m
// against μ G = 254 kN/m; at 0.4: 354 kN/m).
TEST(SeismicChecks, TheYieldCoefficientBalancesFrictionAgainstInertiaAndThrust) {
  const double h = 6.0;
  const RetainedGround ground = block_wall_behind_level_sand(h);
  const GroundMotion motion = tapered_sine();
  const SeismicChecks c = seismic_checks(ground, kG, motion);
  ASSERT_TRUE(c.yield_coefficient);
  const double ky = *c.yield_coefficient;
  EXPECT_GT(ky, 0.2);
  EXPECT_LT(ky, 0.4);
  const auto kae = mononobe_okabe_kae(35 * kDeg, 0.0, 90 * kDeg, 0.0, ky, 0.0);
  const double weight = 2400.0 * 18.0 * kG;
  const double balance = 0.6 * weight - ky * weight - 0.5 * *kae.ka * 1800.0 * kG * h * h;
  EXPECT_NEAR(balance / weight, 0.0, 1e-5);
  // At the motion's peak (k_h = 0.5 > k_y) the wall slides under the checks, and Newmark's block
  // with a_y = k_y g slides over the motion.
  EXPECT_NEAR(c.horizontal_coefficient, 0.5, 1e-3);
  EXPECT_LT(c.wall.sliding, 1.0);
  EXPECT_NEAR(*c.mononobe_okabe, c.thrust_coefficient, 1e-6 * c.thrust_coefficient);
  EXPECT_GT(c.newmark.displacement, 0.0);
  EXPECT_GT(c.richards_elms, 0.0);
}

// The same wall carrying a static thrust E_h0 (δ = 0: E_v0 = 0) when the motion starts, the
// dynamic increment the Mononobe–Okabe one (eq. 28b.1): at k_y,
//   μ G = k_y G + E_h0 + ½ (K_AE(k_y) − K_A) γ H².
// With E_h0 the active thrust ½ K_A γ H² it is the k_y above; with the at-rest thrust
// ½ (1 − sin φ) γ H² (Jaky) it is smaller, and with μ G − E_h0 = 0 it is 0.
TEST(SeismicChecks, TheYieldCoefficientUnderACarriedThrustBalancesItsIncrement) {
  const double h = 6.0;
  const RetainedGround ground = block_wall_behind_level_sand(h);
  const GroundMotion motion = tapered_sine();
  const double weight = 2400.0 * 18.0 * kG, gamma_h2 = 1800.0 * kG * h * h;
  const double ka = *mononobe_okabe_kae(35 * kDeg, 0.0, 90 * kDeg, 0.0, 0.0, 0.0).ka;
  const auto balance = [&](double ky, double carried) {
    const double kae = *mononobe_okabe_kae(35 * kDeg, 0.0, 90 * kDeg, 0.0, ky, 0.0).ka;
    return (0.6 * weight - ky * weight - carried - 0.5 * (kae - ka) * gamma_h2) / weight;
  };
  const double active = 0.5 * ka * gamma_h2;
  const auto under_active = carried_thrust_yield(ground, kG, motion, active, 0.0);
  ASSERT_TRUE(under_active.yield_coefficient);
  EXPECT_NEAR(balance(*under_active.yield_coefficient, active), 0.0, 1e-4);
  EXPECT_NEAR(*under_active.yield_coefficient, *seismic_checks(ground, kG, motion).yield_coefficient,
              1e-3);
  const double at_rest = 0.5 * (1.0 - std::sin(35 * kDeg)) * gamma_h2;
  const auto under_at_rest = carried_thrust_yield(ground, kG, motion, at_rest, 0.0);
  ASSERT_TRUE(under_at_rest.yield_coefficient);
  EXPECT_NEAR(balance(*under_at_rest.yield_coefficient, at_rest), 0.0, 1e-4);
  EXPECT_LT(*under_at_rest.yield_coefficient, *under_active.yield_coefficient);
  EXPECT_GT(under_at_rest.newmark.displacement, under_active.newmark.displacement);
  const auto at_its_limit = carried_thrust_yield(ground, kG, motion, 0.6 * weight, 0.0);
  EXPECT_EQ(at_its_limit.yield_coefficient.value_or(-1.0), 0.0);
}

}  // namespace
}  // namespace sphwall
