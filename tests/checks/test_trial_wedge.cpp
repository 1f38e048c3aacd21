// The trial wedge (checks/trial_wedge) against closed forms: Rankine's K_a and its thrust with
// cohesion, Coulomb's K_a for a planar backfill, and a broken backfill (a slope that levels off).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "checks/earth_pressure_coefficients.hpp"
#include "checks/trial_wedge.hpp"

namespace sphwall {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 10.0;  // m/s²: γ = 10 × density

// A wall's back from the heel (0, 0) up to the surface at (H cot α, H), α the back's angle to
// the base (90°: vertical; the soil behind at x < 0), under a backfill rising at β from there
// and levelling off `slope_length` (horizontal) behind it; the soil ends 200 m further back.
WedgeProblem wall_problem(double height, double back_angle, double beta, double slope_length,
                          double phi, double delta, double cohesion, double density) {
  WedgeProblem p;
  p.heel = {0.0, 0.0};
  p.contact_top = {height / std::tan(back_angle), height};
  const Vec2 crest = p.contact_top + Vec2(-slope_length, slope_length * std::tan(beta));
  p.surface = {p.contact_top, crest, crest + Vec2(-200.0, 0.0)};
  p.soil = {density, phi, cohesion};
  p.wall_friction = delta;
  return p;
}

double ka_of(const WedgeProblem& p, double thrust) {
  const double h = p.retained_height();
  return 2.0 * thrust / (p.soil.density * kG * h * h);
}

TEST(TrialWedge, LevelSandBehindASmoothVerticalBackIsRankine) {
  // φ = 30°: K_a = tan²(30°) = 1/3 exactly; the critical plane at 45° + φ/2 = 60°.
  const auto p = wall_problem(5.0, 90 * kDeg, 0.0, 0.0, 30 * kDeg, 0.0, 0.0, 1800.0);
  const ActiveThrust t = active_thrust(p, kG);
  ASSERT_TRUE(t.found);
  EXPECT_NEAR(ka_of(p, t.thrust), 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(t.slip_angle / kDeg, 60.0, 1e-4);
  EXPECT_DOUBLE_EQ(t.crack_depth, 0.0);
  EXPECT_NEAR(t.vertical, 0.0, 1e-9 * t.thrust);
  // A linear pressure: the resultant at H/3.
  const ThrustOnWall w = thrust_on_wall(p, kG);
  EXPECT_NEAR(w.application_height, 5.0 / 3.0, 1e-6);
}

TEST(TrialWedge, CohesiveLevelBackfillIsRankineWithItsTensionCrack) {
  // φ = 30°, c = 10 kPa, γ = 18 kN/m³, H = 6 m: ½γH²K_a − 2cH√K_a + 2c²/γ = 108 000 − 69 282
  // + 11 111 = 49 829 N/m, with the crack z_c = 2c/(γ√K_a) = 1.9245 m (Rankine; the critical
  // crack of the wedge, docs/method.md §22) and the resultant at (H − z_c)/3 above the heel.
  const double gamma = 18e3, c = 10e3, h = 6.0, ka = 1.0 / 3.0;
  const double expected =
      0.5 * gamma * h * h * ka - 2.0 * c * h * std::sqrt(ka) + 2.0 * c * c / gamma;
  ASSERT_NEAR(expected, 49829.0, 1.0);
  const auto p = wall_problem(h, 90 * kDeg, 0.0, 0.0, 30 * kDeg, 0.0, c, gamma / kG);
  const ActiveThrust t = active_thrust(p, kG);
  ASSERT_TRUE(t.found);
  EXPECT_NEAR(t.thrust / expected, 1.0, 1e-8);
  EXPECT_NEAR(rankine_active_thrust(gamma, h, 30 * kDeg, c) / expected, 1.0, 1e-12);
  const double crack = 2.0 * c / (gamma * std::sqrt(ka));
  EXPECT_NEAR(t.crack_depth, crack, 1e-4);
  EXPECT_NEAR(t.slip_angle / kDeg, 60.0, 1e-3);
  const ThrustOnWall w = thrust_on_wall(p, kG);
  EXPECT_NEAR(w.application_height / ((h - crack) / 3.0), 1.0, 0.01);
}

TEST(TrialWedge, StrongCohesionHoldsTheWholeBackfill) {
  // H = 3 m < z_c = 2c/(γ√K_a) = 7.7 m: every slip plane lies in the tension zone, nothing
  // presses on the wall.
  const auto p = wall_problem(3.0, 90 * kDeg, 0.0, 0.0, 30 * kDeg, 0.0, 40e3, 1800.0);
  const ActiveThrust t = active_thrust(p, kG);
  EXPECT_TRUE(t.found);
  EXPECT_TRUE(t.soil_stands);
  EXPECT_DOUBLE_EQ(t.thrust, 0.0);
  EXPECT_NEAR(tension_crack_depth(p.soil, kG), 2.0 * 40e3 / (18e3 / std::sqrt(3.0)), 1e-9);
}

// Adhesion c_w on a smooth vertical back under level cohesive backfill. The wedge of slip angle
// θ, cut by the crack z_c = 2c/(γ√K_a), weighs W = ½γ(H² − z_c²) cot θ and is held by the wall's
// adhesion C_w = c_w (H − z_c) upward; projecting its force polygon normal to the soil's
// reaction R (inclined φ to the plane's normal) gives
//   P(θ) = (W − C_w) tan(θ − φ) − c (H − z_c) cos φ / (sin θ cos(θ − φ)),
// the wall's force, whose maximum over θ is the thrust (derived here by hand from the polygon,
// independently of the implementation's general profile). Adhesion lowers the thrust and
// flattens the critical plane; c_w = 0 gives back Rankine's 60°.
TEST(TrialWedge, AdhesionOnTheBackIsTheForcePolygonsMaximum) {
  const double gamma = 18e3, c = 10e3, h = 6.0, phi = 30 * kDeg;
  const double zc = 2.0 * c / (gamma * std::sqrt(1.0 / 3.0));
  double previous = 0.0, previous_angle = 90 * kDeg;
  for (const double cw : {0.0, 5e3, 10e3}) {
    double best = -1e30, best_angle = 0.0;
    for (int k = 1; k < 200000; ++k) {
      const double theta = phi + (90 * kDeg - phi) * k / 200000.0;
      const double w = 0.5 * gamma * (h * h - zc * zc) / std::tan(theta);
      const double force = (w - cw * (h - zc)) * std::tan(theta - phi) -
                           c * (h - zc) * std::cos(phi) / (std::sin(theta) * std::cos(theta - phi));
      if (force > best) best = force, best_angle = theta;
    }
    auto p = wall_problem(h, 90 * kDeg, 0.0, 0.0, phi, 0.0, c, gamma / kG);
    p.wall_adhesion = cw;
    const ActiveThrust t = active_thrust(p, kG);
    ASSERT_TRUE(t.found);
    EXPECT_NEAR(t.thrust / best, 1.0, 1e-6) << cw;
    EXPECT_NEAR(t.slip_angle, best_angle, 0.01 * kDeg) << cw;
    EXPECT_NEAR(t.adhesion, cw * (h - zc), 1e-6 * (1.0 + cw)) << cw;
    if (cw > 0.0) {
      EXPECT_LT(t.thrust, previous) << cw;
      EXPECT_LT(t.slip_angle, previous_angle) << cw;
    } else {
      EXPECT_NEAR(best_angle / kDeg, 60.0, 1e-3);
    }
    previous = t.thrust;
    previous_angle = t.slip_angle;
  }
}

// Coulomb's closed form, K_a = sin²(α+φ) / {sin²α sin(α−δ)[1 + √(sin(φ+δ)sin(φ−β) /
// (sin(α−δ)sin(α+β)))]²}, the exact maximum of the plane wedge's thrust over ρ for c = 0.
struct CoulombCase {
  const char* source;
  double phi, delta, alpha, beta;  // degrees
  double published_ka;             // 0: none quoted; the closed form computed here instead
};

TEST(TrialWedge, PlanarBackfillIsCoulombsClosedForm) {
  const CoulombCase cases[] = {
      // Smith's Elements of Soil Mechanics (Smith 2006), Example 6.7: φ = 20°, δ = 10°,
      // vertical back, level backfill: K_a = 0.4467.
      {"Smith 2006, Example 6.7", 20, 10, 90, 0, 0.4467},
      // No table at hand for the next three (a sloping backfill, a battered back): the closed
      // form above, evaluated here independently of the trial wedge, is the reference.
      {"sloping backfill, rough vertical back", 30, 20, 90, 10, 0.0},
      {"back leaning towards the toe, as the default case's wall", 35, 0, 60.64, 0, 0.0},
      {"back leaning into the soil, sloping backfill", 30, 15, 100, 15, 0.0},
  };
  for (const auto& c : cases) {
    const double phi = c.phi * kDeg, delta = c.delta * kDeg, alpha = c.alpha * kDeg,
                 beta = c.beta * kDeg;
    const double root = std::sqrt(std::sin(phi + delta) * std::sin(phi - beta) /
                                  (std::sin(alpha - delta) * std::sin(alpha + beta)));
    const double closed =
        std::pow(std::sin(alpha + phi), 2) /
        (std::pow(std::sin(alpha), 2) * std::sin(alpha - delta) * std::pow(1.0 + root, 2));
    if (c.published_ka > 0.0) EXPECT_NEAR(closed / c.published_ka, 1.0, 5e-4) << c.source;
    const auto coulomb = coulomb_ka(phi, delta, alpha, beta);
    ASSERT_TRUE(coulomb.ka) << c.source;
    EXPECT_NEAR(*coulomb.ka / closed, 1.0, 1e-12) << c.source;

    const auto p = wall_problem(4.0, alpha, beta, 500.0, phi, delta, 0.0, 1800.0);
    const ActiveThrust t = active_thrust(p, kG);
    ASSERT_TRUE(t.found) << c.source;
    const double reference = c.published_ka > 0.0 ? c.published_ka : closed;
    EXPECT_NEAR(ka_of(p, t.thrust) / reference, 1.0, 0.005) << c.source;
    EXPECT_NEAR(ka_of(p, t.thrust) / closed, 1.0, 1e-7) << c.source;
    // The resultant acts at δ to the back's normal.
    const double back_normal_angle = alpha - delta;  // of the resultant below the horizontal
    EXPECT_NEAR(std::atan2(t.vertical, t.horizontal), 0.5 * std::numbers::pi - back_normal_angle,
                1e-9)
        << c.source;
  }
}

TEST(TrialWedge, ClosedFormRefusesABackfillSteeperThanPhi) {
  const auto k = coulomb_ka(30 * kDeg, 0.0, 90 * kDeg, 35 * kDeg);
  EXPECT_FALSE(k.ka);
  EXPECT_NE(k.message.find("steeper than the friction angle"), std::string::npos) << k.message;
  // The trial wedge still gives a thrust, but only the soil's end bounds it: its critical
  // plane is the flattest that meets the surface, and it says so.
  const auto p = wall_problem(4.0, 90 * kDeg, 35 * kDeg, 20.0, 30 * kDeg, 0.0, 0.0, 1800.0);
  auto steep = p;
  steep.surface.pop_back();  // the slope runs to the back limit
  const ActiveThrust t = active_thrust(steep, kG);
  ASSERT_TRUE(t.found);
  EXPECT_TRUE(t.at_back_limit);
}

// Culmann's construction by arithmetic, independently: for a vertical back (0,0)–(0,H) under
// a slope at β for `a` metres behind the wall, then level, the wedge above the plane at ρ from
// the heel has the area of the polygon heel–top–(crest)–daylight, and the force triangle
// gives E(ρ) = W sin(ρ − φ) / cos(ρ − φ − δ). Its largest value on a fine scan of ρ.
double culmann_by_scan(double h, double beta, double a, double phi, double delta, double gamma) {
  const double crest_y = h + a * std::tan(beta);
  double best = 0.0;
  for (int k = 1; k < 400000; ++k) {
    const double rho = 0.5 * std::numbers::pi * k / 400000.0;
    // The plane y = x' tan ρ (x' behind the wall) meets the slope y = h + x' tan β where
    // x' = h / (tan ρ − tan β) if that is before the crest, else the level y = crest_y.
    double area;
    const double on_slope = rho > beta ? h / (std::tan(rho) - std::tan(beta)) : 1e300;
    if (on_slope <= a) {
      area = 0.5 * h * on_slope;  // triangle heel–top–daylight: ½ × base H × lever x'
    } else {
      const double x = crest_y / std::tan(rho);
      // heel (0,0), top (0,h), crest (a, crest_y), daylight (x, crest_y), x' behind the wall:
      // the shoelace formula.
      area = 0.5 * std::abs(a * crest_y - a * h - x * crest_y);
    }
    const double e = gamma * area * std::sin(rho - phi) / std::cos(rho - phi - delta);
    best = std::max(best, e);
  }
  return best;
}

TEST(TrialWedge, BrokenBackfillAgainstCulmannsConstruction) {
  // No published worked example with its numbers was found for a slope that levels off; the
  // references are (1) Culmann's construction done independently above, (2) the planar slope's
  // Coulomb value while the critical plane meets the slope before it levels off, (3) the level
  // backfill, bounding it from below, and the level backfill under the slope's whole height as
  // a surcharge, from above. φ = 30°, δ = 20°, β = 20°, H = 4 m, γ = 18 kN/m³.
  const double phi = 30 * kDeg, delta = 20 * kDeg, beta = 20 * kDeg, h = 4.0, gamma = 18e3;
  for (const double a : {1.0, 2.5, 6.0}) {
    const auto p = wall_problem(h, 90 * kDeg, beta, a, phi, delta, 0.0, gamma / kG);
    const ActiveThrust t = active_thrust(p, kG);
    ASSERT_TRUE(t.found);
    EXPECT_NEAR(t.thrust / culmann_by_scan(h, beta, a, phi, delta, gamma), 1.0, 0.02) << a;
    EXPECT_NEAR(t.thrust / culmann_by_scan(h, beta, a, phi, delta, gamma), 1.0, 1e-6) << a;
  }
  // (2) A long slope: the critical plane meets it (Coulomb's plane at β) before it levels off.
  const double planar = *coulomb_ka(phi, delta, 90 * kDeg, beta).ka * 0.5 * gamma * h * h;
  const auto long_slope = wall_problem(h, 90 * kDeg, beta, 20.0, phi, delta, 0.0, gamma / kG);
  EXPECT_NEAR(active_thrust(long_slope, kG).thrust / planar, 1.0, 1e-8);
  // (3) A short slope rising s = 0.1 m: between the level backfill and the level backfill
  // under a surcharge γs; both Coulomb, level: ½K_aγH² and K_a(½γH² + γsH).
  const double ka = *coulomb_ka(phi, delta, 90 * kDeg, 0.0).ka;
  const double s = 0.1;
  const auto short_slope =
      wall_problem(h, 90 * kDeg, beta, s / std::tan(beta), phi, delta, 0.0, gamma / kG);
  const double e = active_thrust(short_slope, kG).thrust;
  EXPECT_GT(e, 0.5 * ka * gamma * h * h);
  EXPECT_LT(e, ka * (0.5 * gamma * h * h + gamma * s * h));
}

TEST(TrialWedge, UniformSurchargeAddsKaQH) {
  // Coulomb, level, vertical back: the surcharge's weight q H cot ρ has the soil's dependence on
  // ρ, so E_a = K_a(½γH² + qH) (e.g. Craig's Soil Mechanics, the surcharge term).
  const double phi = 32 * kDeg, delta = 15 * kDeg, h = 3.0, gamma = 19e3, q = 12e3;
  auto p = wall_problem(h, 90 * kDeg, 0.0, 0.0, phi, delta, 0.0, gamma / kG);
  p.surcharges = {{"traffic", q, -100.0, 0.0}};
  const double ka = *coulomb_ka(phi, delta, 90 * kDeg, 0.0).ka;
  EXPECT_NEAR(active_thrust(p, kG).thrust / (ka * (0.5 * gamma * h * h + q * h)), 1.0, 1e-8);
  // The uniform surcharge's part is uniform: the resultant of ½K_aγH² at H/3 and K_a qH at H/2.
  const double soil = 0.5 * ka * gamma * h * h, load = ka * q * h;
  EXPECT_NEAR(thrust_on_wall(p, kG).application_height,
              (soil * h / 3.0 + load * h / 2.0) / (soil + load), 1e-6);
}

// Lancellotta 2002's passive coefficient of the horizontal thrust, against the values
// physics §18 quotes from it (φ 30°: δ 15° → 4.29, δ 20° → 4.63) and Rankine's (1 + sin φ)/
// (1 − sin φ) = 3 at δ = 0.
TEST(LancellottaKp, MatchesThePapersValuesAndRankinesAtZeroWallFriction) {
  const double deg = std::numbers::pi / 180.0;
  EXPECT_NEAR(lancellotta_kp(30.0 * deg, 0.0), 3.0, 1e-12);
  EXPECT_NEAR(lancellotta_kp(30.0 * deg, 15.0 * deg), 4.29, 0.005);
  EXPECT_NEAR(lancellotta_kp(30.0 * deg, 20.0 * deg), 4.63, 0.005);
  EXPECT_NEAR(lancellotta_kp(28.71 * deg, 0.0), 1.0 / rankine_ka(28.71 * deg), 1e-12);
}

}  // namespace
}  // namespace sphwall
