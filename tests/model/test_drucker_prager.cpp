// Drucker–Prager stress update (docs/method.md §8, Bui et al. 2008): one test per yield regime,
// each against a stress state computed by hand.
//
// Shared material: E = 7.5 MPa, ν = 0.25, so G = E/(2(1+ν)) = 7.5e6/2.5 = 3 MPa and
// K = E/(3(1−2ν)) = 7.5e6/1.5 = 5 MPa; φ = 30°, c = 10 kPa, so (plane strain)
//   α_φ = tan30°/√(9 + 12·⅓) = (1/√3)/√13 = 1/√39 = 0.16012815380508713
//   k_c = 3·10⁴/√13                                = 8320.502943378437 Pa
//   apex I1 = k_c/α_φ = 3c/tanφ = 3c√3               = 51961.524227066315 Pa.
// Reference "pure shear" state on the yield surface: σxx = σyy = σzz = −100 kPa (I1 = −300 kPa,
// s = 0 except s_xy = τ, so √J2 = τ) with τ = k_c − α_φ I1 = k_c + 3e5 α_φ = 56358.949084904576 Pa.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/materials/drucker_prager.hpp"
#include "model/materials/linear_elastic.hpp"
#include "material_point.hpp"

namespace sphwall {
namespace {

constexpr double kDensity = 1800.0;
constexpr double kDegree = std::numbers::pi / 180.0;
const ElasticModuli kModuli{7.5e6, 0.25};
constexpr double kShear = 3.0e6;
constexpr double kAlpha = 0.16012815380508713;
constexpr double kCohesionTerm = 8320.502943378437;
constexpr double kTauOnSurface = 56358.949084904576;

DruckerPrager soil(double dilatancy_deg) {
  return DruckerPrager(kDensity, kModuli, 30.0 * kDegree, 1.0e4, dilatancy_deg * kDegree);
}

using testing::make_rate;
using testing::make_stress;
using testing::relative_yield;

TEST(DruckerPrager, ConstantsForThirtyDegreesAndTenKilopascal) {
  const DruckerPrager m = soil(0.0);
  EXPECT_NEAR(m.alpha_phi(), kAlpha, 1e-15);
  EXPECT_NEAR(m.k_c(), kCohesionTerm, 1e-9);
  EXPECT_EQ(m.model(), "drucker_prager");
  // wave speed √(M/ρ), M = K + 4G/3 = 5e6 + 4e6 = 9e6 Pa: √(9e6/1800) = √5000.
  EXPECT_NEAR(m.wave_speed(), std::sqrt(5000.0), 1e-12);
}

TEST(DruckerPrager, YieldFunctionOfAHandState) {
  // σ = (−120, −90, −100, xy 4) kPa: I1 = −310 kPa,
  // J2 = ⅙[(σx−σy)² + (σy−σz)² + (σz−σx)²] + σxy² = ⅙(9e8 + 1e8 + 4e8) + 1.6e7 = 2.49333…e8,
  // √J2 = 15790.292376436015, f = √J2 − 310e3 α_φ − k_c = −42169.93824651943 Pa.
  const Stress s = make_stress(-120e3, -90e3, -100e3, 4e3);
  EXPECT_NEAR(drucker_prager_yield(s, kAlpha, kCohesionTerm), -42169.93824651943, 1e-8);
}

// One step of the elastic state below (f = −42 kPa) under `integration`, by the soil and by the
// linear-elastic material; the soil must not yield and must give the elastic stress bit for bit.
Stress elastic_step_inside_the_surface(StressIntegration integration) {
  DruckerPrager m = soil(10.0);
  LinearElastic elastic(kDensity, kModuli);
  m.set_stress_integration(integration);
  elastic.set_stress_integration(integration);
  const Stress start = make_stress(-120e3, -90e3, -100e3, 4e3);
  const Mat2 rate = make_rate(1e-3, -5e-4, 2e-4);
  MaterialState state;
  MaterialState elastic_state;
  const Stress out = m.update(start, rate, 1e-3, 1e-4, state);
  const Stress expected = elastic.update(start, rate, 1e-3, 1e-4, elastic_state);
  EXPECT_EQ(out.plane, expected.plane);
  EXPECT_EQ(out.zz, expected.zz);
  EXPECT_EQ(out.plane(0, 1), out.plane(1, 0));
  EXPECT_EQ(state.plastic_strain, 0.0);
  return out;
}

TEST(DruckerPrager, ElasticInsideTheSurfaceMatchesLinearElastic) {
  // The state above (f = −42 kPa) with ε̇ = [[1e-3, 2e-4], [2e-4, −5e-4]], ω̇xy = 1e-3, Δt = 1e-4.
  // Jaumann [[2ω̇σxy, ω̇(σyy−σxx)], [·, −2ω̇σxy]] = [[8, 30], [30, −8]] Pa/s.
  // tr ε̇ = 5e-4: K tr ε̇ = 2500; 2G ė = 6e6·(8.333e-4, −6.667e-4, −1.667e-4 zz, 2e-4 xy)
  //   = (5000, −4000, −1000, 1200).
  // σ̇ = (8 + 5000 + 2500, −8 − 4000 + 2500, −1000 + 2500, 30 + 1200) = (7508, −1508, 1500, 1230),
  // so σ ← σ + 1e-4 σ̇ = (−119999.2492, −90000.1508, −99999.85, 4000.123), by the default step
  // (the elastic trial is the whole step) and by forward Euler alike.
  for (const auto integration :
       {StressIntegration::BackwardEulerReturn, StressIntegration::ForwardEuler}) {
    const Stress out = elastic_step_inside_the_surface(integration);
    EXPECT_NEAR(out.plane(0, 0), -119999.2492, 1e-8);
    EXPECT_NEAR(out.plane(1, 1), -90000.1508, 1e-8);
    EXPECT_NEAR(out.zz, -99999.85, 1e-8);
    EXPECT_NEAR(out.plane(0, 1), 4000.123, 1e-8);
  }
}

TEST(DruckerPrager, TheMidpointRuleTakesTheJaumannTermsAtTheHalfStep) {
  // The state and rates above under time.stress_integration = midpoint (docs/method.md §7a):
  // σ½ = σ + ½Δt σ̇ = (−119999.6246, −90000.0754, −99999.925, 4000.0615); its Jaumann terms
  // 2ω̇σxy = 8.000123, ω̇(σyy − σxx) = 29.9995492 replace 8 and 30, so
  // σ ← (−119999.2491999877, −90000.1508000123, −99999.85, 4000.12299995492).
  const Stress out = elastic_step_inside_the_surface(StressIntegration::Midpoint);
  EXPECT_NEAR(out.plane(0, 0), -119999.2491999877, 1e-8);
  EXPECT_NEAR(out.plane(1, 1), -90000.1508000123, 1e-8);
  EXPECT_NEAR(out.zz, -99999.85, 1e-8);
  EXPECT_NEAR(out.plane(0, 1), 4000.12299995492, 1e-8);
}

TEST(DruckerPrager, PlasticLoadingStaysOnTheSurface) {
  // Pure-shear state on the surface, ψ = φ = 30° (associated: α_ψ = α_φ = 1/√39), ε̇ =
  // [[2e-2, 1e-2], [1e-2, −2e-2]], Δt = 1e-3, no spin. tr ε̇ = 0, s:ε̇ = 2 τ ε̇xy, so
  //   λ̇ = (G/τ)(2τ·1e-2) / (9 α_φ α_ψ K + G) = 6e4 / (45e6/39 + 3e6) = 0.014444444444444444.
  // Plastic corrector −λ̇ [3K α_ψ I + G s/τ]: normal −λ̇·1.5e7/√39 = −34694.433324435546 Pa/s,
  //   shear rate 2Gε̇xy − λ̇G = 6e4 − 43333.333… = 16666.666666666667 Pa/s;
  //   ė_xx = −ė_yy = 2e-2 gives ±2G·2e-2 = ±1.2e5 Pa/s on the normals (ė_zz = 0).
  // Trial (Δt = 1e-3): mean −100034.69443332444, s_xx = −s_yy = 120, s_zz = 0,
  //   s_xy = τ + 16.666… = 56375.615751571244; √J2 = √(120² + s_xy²) = 56375.743466217878.
  // The linear part keeps f = 0: −α_φ I1 + k_c = 56375.615751571244 = s_xy, so the scaling
  //   r = 0.99999773458159872 removes the second-order drift: s_xx = 119.99972815…,
  //   s_xy = 56375.488037213937.
  // Plastic strain: Δt λ̇ + (1 − r)√J2/G = 1.4444444444444444e-5 + 4.2571548877990728e-8.
  // (The forward-Euler form of docs/method.md §7a, whose algebra this is.)
  DruckerPrager m = soil(30.0);
  m.set_stress_integration(StressIntegration::ForwardEuler);
  const Stress start = make_stress(-1e5, -1e5, -1e5, kTauOnSurface);
  ASSERT_LT(relative_yield(start, m), 1e-14);
  MaterialState state;
  state.plastic_strain = 1e-3;
  const Stress out = m.update(start, make_rate(2e-2, -2e-2, 1e-2), 0.0, 1e-3, state);

  EXPECT_LT(relative_yield(out, m), 1e-9);
  EXPECT_NEAR(out.plane(0, 0), -99914.694705174644, 1e-6);
  EXPECT_NEAR(out.plane(1, 1), -100154.69416147423, 1e-6);
  EXPECT_NEAR(out.zz, -100034.69443332444, 1e-6);
  EXPECT_NEAR(out.plane(0, 1), 56375.488037213937, 1e-6);
  EXPECT_NEAR(out.plane(1, 0), 56375.488037213937, 1e-6);
  const double increment = state.plastic_strain - 1e-3;
  EXPECT_GT(increment, 0.0);
  EXPECT_NEAR(increment, 1.4444444444444444e-5 + 4.2571548877990728e-8, 1e-15);
}

// The default step (docs/method.md §7a, eq. 7a.3) on the state and rate above. The elastic
// trial adds 2G ė Δt = (120, −120, 0, 60) Pa; the backward-Euler return to the cone is the one
// point σ with (i) f(σ) = 0, (ii) s parallel to the trial's, and one Δλ for both (iii)
// √J2_tr − √J2 = G Δλ and (iv) I1_tr − I1 = 9 K α_ψ Δλ (the potential's gradient
// s/(2√J2) + α_ψ I, de Souza Neto, Perić & Owen 2008, §8.3.2), (v) Δλ the plastic strain's step.
TEST(DruckerPrager, TheReturnMappingEndsOnTheConeAlongThePotentialsGradient) {
  const DruckerPrager m = soil(30.0);
  const double G = kModuli.shear(), K = kModuli.bulk();
  const Stress start = make_stress(-1e5, -1e5, -1e5, kTauOnSurface);
  MaterialState state;
  const Stress out = m.update(start, make_rate(2e-2, -2e-2, 1e-2), 0.0, 1e-3, state);
  const double trial_xx = 120.0, trial_xy = kTauOnSurface + 60.0;  // the trial's deviator
  const double trial_root_j2 = std::sqrt(trial_xx * trial_xx + trial_xy * trial_xy);
  const double mean = (out.plane(0, 0) + out.plane(1, 1) + out.zz) / 3.0;
  const double s_xx = out.plane(0, 0) - mean, s_xy = out.plane(0, 1);
  const double root_j2 = std::sqrt(s_xx * s_xx + s_xy * s_xy);  // s_yy = −s_xx, s_zz = 0
  EXPECT_LT(relative_yield(out, m), 1e-12);                                   // (i)
  EXPECT_NEAR(s_xx / s_xy, trial_xx / trial_xy, 1e-12);                      // (ii)
  EXPECT_NEAR(out.zz - mean, 0.0, 1e-9);
  const double step = state.plastic_strain;                                   // (v)
  EXPECT_GT(step, 0.0);
  EXPECT_NEAR(trial_root_j2 - root_j2, G * step, 1e-9 * trial_root_j2);      // (iii)
  EXPECT_NEAR(-3e5 - 3.0 * mean, 9.0 * K * m.alpha_psi() * step, 1e-6);      // (iv)
}

TEST(DruckerPrager, RadialPlasticLoadingNeedsNoReturn) {
  // Same state, pure shear ε̇xy = 1e-2 (parallel to s), ψ = 30°: the linear consistency is exact,
  // σxy ← τ + 1e-3·16666.666666666667, normals ← −1e5 − 1e-3·34694.433324435546 (see above), and
  // the plastic strain grows by exactly Δt λ̇ = 1.4444444444444444e-5 (no scaling needed).
  const DruckerPrager m = soil(30.0);
  const Stress start = make_stress(-1e5, -1e5, -1e5, kTauOnSurface);
  MaterialState state;
  const Stress out = m.update(start, make_rate(0.0, 0.0, 1e-2), 0.0, 1e-3, state);
  EXPECT_LT(relative_yield(out, m), 1e-12);
  EXPECT_NEAR(out.plane(0, 1), 56375.615751571244, 1e-6);
  EXPECT_NEAR(out.plane(0, 0), -100034.69443332444, 1e-6);
  EXPECT_NEAR(out.plane(1, 1), -100034.69443332444, 1e-6);
  EXPECT_NEAR(out.zz, -100034.69443332444, 1e-6);
  EXPECT_NEAR(state.plastic_strain, 1.4444444444444444e-5, 1e-15);
}

TEST(DruckerPrager, TensionBeyondTheApexCracksToTheApex) {
  // σ = (30, 20, 25, xy 5) kPa, no strain rate: I1 = 75 kPa, −α_φ I1 + k_c = −3689.1 < 0.
  // Cracking shifts each normal by ⅓(75000 − 51961.524227066315) = 7679.491924311228 →
  //   (22320.508, 12320.508, 17320.508), I1 = 3c√3 = 51961.524227066315, deviator unchanged.
  // Then −α_φ I1 + k_c = 0 < √J2, so r = 0: σ = ⅓ I1 I = c√3 I = 17320.508075688773 I, σxy = 0.
  // √J2 before scaling = √(½(5000² + 5000² + 0 + 2·5000²)) = √5e7 = 7071.067811865475, so the
  //   equivalent plastic strain grows by √J2/G = 2.3570226039551583e-3.
  const DruckerPrager m = soil(10.0);
  const Stress start = make_stress(30e3, 20e3, 25e3, 5e3);
  MaterialState state;
  const Stress out = m.update(start, Mat2::Zero(), 0.0, 1e-3, state);
  EXPECT_NEAR(out.trace(), 51961.524227066315, 1e-9 * 51961.524227066315);
  EXPECT_NEAR(out.plane(0, 0), 17320.508075688773, 1e-9 * 17320.508075688773);
  EXPECT_NEAR(out.plane(1, 1), 17320.508075688773, 1e-9 * 17320.508075688773);
  EXPECT_NEAR(out.zz, 17320.508075688773, 1e-9 * 17320.508075688773);
  EXPECT_NEAR(out.plane(0, 1), 0.0, 1e-9 * 17320.508075688773);
  EXPECT_NEAR(state.plastic_strain, 7071.067811865475 / kShear, 1e-15);
}

TEST(DruckerPrager, UnloadingFromTheSurfaceIsElastic) {
  // Pure-shear state on the surface, ε̇xy = −1e-2: s:ε̇ = −2τ·1e-2 < 0, tr ε̇ = 0 → λ̇ < 0, elastic.
  // σxy ← τ + Δt·2G·(−1e-2) = τ − 1e-3·6e4 = τ − 60 Pa; normals unchanged; f = −60 Pa.
  const DruckerPrager m = soil(30.0);
  const LinearElastic elastic(kDensity, kModuli);
  const Stress start = make_stress(-1e5, -1e5, -1e5, kTauOnSurface);
  const Mat2 rate = make_rate(0.0, 0.0, -1e-2);
  MaterialState state;
  state.plastic_strain = 2e-3;
  MaterialState elastic_state;
  const Stress out = m.update(start, rate, 0.0, 1e-3, state);
  const Stress expected = elastic.update(start, rate, 0.0, 1e-3, elastic_state);
  EXPECT_EQ(out.plane, expected.plane);
  EXPECT_EQ(out.zz, expected.zz);
  EXPECT_NEAR(out.plane(0, 1), kTauOnSurface - 60.0, 1e-8);
  EXPECT_EQ(out.plane(0, 0), -1e5);
  EXPECT_EQ(out.zz, -1e5);
  EXPECT_NEAR(drucker_prager_yield(out, m.alpha_phi(), m.k_c()), -60.0, 1e-8);
  EXPECT_EQ(state.plastic_strain, 2e-3);
}

TEST(DruckerPrager, ZeroDilatancyKeepsTheMeanStressElastic) {
  // ψ = 0: the corrector −λ̇ G s/√J2 is traceless (s includes s_zz), so I1 after a plastic step is
  // the elastic I1. State with s_zz ≠ 0 so that dropping the zz correction would show:
  // σ = (−130, −90, −80) kPa, mean −100 kPa, s = (−30, 10, 20) kPa, ½ s:s (normals) = 7e8;
  // on the surface √J2 = τ_ref, so σxy = √(τ_ref² − 7e8) = 49762.74853698162 Pa.
  // ε̇ = [[1e-3, 1e-2], [1e-2, 2e-3]] dilates (tr ε̇ = 3e-3) and shears: λ̇ > 0.
  // Elastic I1 rate 3K tr ε̇ = 4.5e4 Pa/s → I1 = −3e5 + 45 = −299955 Pa after Δt = 1e-3.
  const DruckerPrager m = soil(0.0);
  const LinearElastic elastic(kDensity, kModuli);
  const Stress start = make_stress(-130e3, -90e3, -80e3, 49762.74853698162);
  ASSERT_LT(relative_yield(start, m), 1e-14);
  const Mat2 rate = make_rate(1e-3, 2e-3, 1e-2);
  MaterialState state;
  MaterialState elastic_state;
  const Stress out = m.update(start, rate, 0.0, 1e-3, state);
  const Stress trial = elastic.update(start, rate, 0.0, 1e-3, elastic_state);
  EXPECT_GT(state.plastic_strain, 0.0);
  EXPECT_GT(std::abs(out.plane(0, 1) - trial.plane(0, 1)), 1.0);  // the deviator was corrected
  EXPECT_NEAR(out.trace(), -299955.0, 1e-9 * 3e5);
  EXPECT_NEAR(out.trace(), trial.trace(), 1e-9 * 3e5);
  EXPECT_LT(relative_yield(out, m), 1e-9);
}

TEST(DruckerPrager, OnSurfaceToleranceIsRelative) {
  // Loading shear ε̇xy = 1e-2 from just inside the surface, with a step Δt = 1e-9 so short that
  // the elastic trial (+6e4·1e-9 = 6e-5 Pa on σxy) cannot reach the surface by itself.
  // s_xy = τ(1 − 1e-12) (f ≈ −5.6e-8 Pa) is within round-off of f = 0 and yields:
  //   plastic strain Δt λ̇ = 1e-9 · 1.4444444444444444e-2 (λ̇ of the test above).
  // s_xy = τ(1 − 1e-6) (f ≈ −0.056 Pa, beyond the 1e-8 relative tolerance of
  //   1e-8·(k_c + 3e5 α_φ + τ) ≈ 1.1e-3 Pa) is elastic: no plastic strain.
  // (The forward-Euler form of docs/method.md §7a: the return mapping needs no tolerance.)
  DruckerPrager m = soil(30.0);
  m.set_stress_integration(StressIntegration::ForwardEuler);
  const Mat2 rate = make_rate(0.0, 0.0, 1e-2);
  MaterialState touching;
  m.update(make_stress(-1e5, -1e5, -1e5, kTauOnSurface * (1.0 - 1e-12)), rate, 0.0, 1e-9, touching);
  EXPECT_NEAR(touching.plastic_strain, 1.4444444444444444e-11, 1e-20);
  MaterialState inside;
  m.update(make_stress(-1e5, -1e5, -1e5, kTauOnSurface * (1.0 - 1e-6)), rate, 0.0, 1e-9, inside);
  EXPECT_EQ(inside.plastic_strain, 0.0);
}

// Dilatancy of the plastic potential g = √J2 + α_ψ I1 with α_ψ = tan ψ/√(9 + 12 tan²ψ)
// (docs/method.md §8). A material point is sheared (ε̇xy = γ̇/2, ε̇xx = 0, plane strain) under a
// constant normal stress σyy = −100 kPa, ε̇yy free, as in a direct simple shear test. In steady
// plastic flow the stress no longer changes, so ε̇ is all plastic and ε̇yy/γ̇ = tan ψ: the
// dilation of Mohr–Coulomb's plane-strain flow with dilatancy angle ψ (Davis 1968; Vermeer & de
// Borst 1984, sin ψ = ε̇v/(ε̇1 − ε̇3)). Bui 2008's g = √J2 + 3 sinψ I1 gives no steady state
// above sin ψ = 1/√108 (ψ ≈ 5.5°): the soil keeps dilating faster than it shears.
double steady_dilation_ratio(const DruckerPrager& m) {
  const double gamma_rate = 1e-2, dt = 1e-3, sigma_yy = -1e5;
  Stress stress = make_stress(-1e5, sigma_yy, -1e5, 0.0);
  MaterialState state;
  double eyy = 0.0;
  // γ = 1: s_zz approaches s_xx (ε̇zz = ε̇xx = 0) only as fast as the plastic shear strain grows;
  // at γ = 0.2 the ratio of ψ = 30° is still 3 % short, at γ = 0.8 within 1e-6.
  for (int step = 0; step < 100000; ++step) {
    // σyy after the step is affine in ε̇yy within one step: solve for σyy = −100 kPa by a secant.
    auto sigma_yy_after = [&](double e) {
      MaterialState trial = state;
      return m.update(stress, make_rate(0.0, e, 0.5 * gamma_rate), 0.0, dt, trial).plane(1, 1);
    };
    for (int k = 0; k < 3; ++k) {
      const double f0 = sigma_yy_after(eyy) - sigma_yy;
      const double f1 = sigma_yy_after(eyy + 1e-6) - sigma_yy;
      if (f1 == f0) break;
      eyy -= f0 * 1e-6 / (f1 - f0);
    }
    stress = m.update(stress, make_rate(0.0, eyy, 0.5 * gamma_rate), 0.0, dt, state);
  }
  EXPECT_NEAR(stress.plane(1, 1), sigma_yy, 1e-6 * 1e5);
  return eyy / gamma_rate;
}

TEST(DruckerPrager, ShearUnderConstantNormalStressDilatesAtTanPsi) {
  for (const double psi_deg : {0.0, 5.0, 13.95, 30.0}) {
    SCOPED_TRACE(psi_deg);
    EXPECT_NEAR(steady_dilation_ratio(soil(psi_deg)), std::tan(psi_deg * kDegree), 1e-6);
  }
}

// Strength reduction (docs/method.md §24) with F = 2 on φ = 30°, c = 10 kPa: tan φ_F = (1/√3)/2
// = 0.28867513459481287, so α_φ = tan φ_F/√(9 + 12 tan²φ_F) = 0.28867513/√10 =
// 0.091287092917527679 and k_c = 3 (c/2)/√10 = 4743.4164902525690 Pa. The dilatancy 40° > φ_F
// = 16.10° is capped at φ_F. F = 1 gives back the scene's constants bit for bit.
TEST(DruckerPrager, StrengthReductionDividesCohesionAndTanPhi) {
  DruckerPrager m = soil(0.0);
  ASSERT_TRUE(m.reduce_strength(2.0));
  EXPECT_NEAR(m.alpha_phi(), 0.091287092917527679, 1e-15);
  EXPECT_NEAR(m.k_c(), 4743.4164902525690, 1e-9);
  ASSERT_TRUE(m.reduce_strength(1.0));
  EXPECT_EQ(m.alpha_phi(), soil(0.0).alpha_phi());
  EXPECT_EQ(m.k_c(), soil(0.0).k_c());

  // The capped dilatancy: under a pure-shear strain rate on the reduced surface, the plastic
  // volumetric rate is that of ψ = φ_F, as an associated soil of the reduced φ gives.
  DruckerPrager capped = soil(40.0);
  capped.reduce_strength(2.0);
  DruckerPrager associated(kDensity, kModuli, std::atan(std::tan(30.0 * kDegree) / 2.0), 0.5e4,
                           std::atan(std::tan(30.0 * kDegree) / 2.0));
  const double tau = associated.k_c() + 3e5 * associated.alpha_phi();  // on its surface
  const Stress on = make_stress(-1e5, -1e5, -1e5, tau);
  MaterialState a, b;
  const Stress from_capped = capped.update(on, make_rate(0.0, 0.0, 1e-3), 0.0, 1e-3, a);
  const Stress from_associated = associated.update(on, make_rate(0.0, 0.0, 1e-3), 0.0, 1e-3, b);
  EXPECT_NEAR(from_capped.trace(), from_associated.trace(), 1e-9 * std::abs(on.trace()));
  EXPECT_NEAR(from_capped.plane(0, 1), from_associated.plane(0, 1), 1e-9 * tau);

  LinearElastic elastic(kDensity, kModuli);
  EXPECT_FALSE(elastic.reduce_strength(2.0));  // no strength to reduce
}

}  // namespace
}  // namespace sphwall
