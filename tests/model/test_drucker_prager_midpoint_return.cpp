// The generalised midpoint return (docs/method.md §7a, eq. 7a.4) on one material point: it
// ends on the cone, agrees with the backward-Euler return where the deviator does not turn
// within the step, and is second order in Δt on a path whose strain-rate direction turns, where
// the backward-Euler return is first order (Ortiz & Popov 1985, Int. J. Numer. Meth. Eng. 21,
// 1561: the generalised midpoint rule of plasticity is second-order accurate for α = ½ only).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/materials/drucker_prager.hpp"
#include "material_point.hpp"

namespace sphwall {
namespace {

using testing::relative_yield;

constexpr double kDegree = std::numbers::pi / 180.0;

// E = 7.5 MPa, ν = 0.25 (G = 3 MPa, K = 5 MPa), φ = 30°, c = 10 kPa, ψ as given.
DruckerPrager soil(double dilatancy_deg, StressIntegration integration) {
  DruckerPrager m(1800.0, ElasticModuli{7.5e6, 0.25}, 30.0 * kDegree, 1.0e4,
                  dilatancy_deg * kDegree);
  m.set_stress_integration(integration);
  return m;
}

double distance(const Stress& a, const Stress& b) {
  return std::sqrt((a.plane - b.plane).squaredNorm() + (a.zz - b.zz) * (a.zz - b.zz));
}

// From σ = −100 kPa isotropic (inside the cone) over 1 s in `steps` steps: a deviatoric strain
// rate of 0.02/s whose principal direction turns at 2 rad/s, a small volumetric part, and a
// spin 0.3 sin 3t, each taken at the step's middle as the solver does (§16). The path reaches
// the cone and flows along it, its flow direction turning (EndsOnTheCone).
Stress turning_path(StressIntegration integration, double dilatancy_deg, int steps) {
  const DruckerPrager m = soil(dilatancy_deg, integration);
  Stress sigma = testing::make_stress(-1e5, -1e5, -1e5, 0.0);
  MaterialState state;
  const double dt = 1.0 / steps;
  for (int n = 0; n < steps; ++n) {
    const double t = (n + 0.5) * dt;
    const double c = 0.02 * std::cos(2.0 * t), s = 0.02 * std::sin(2.0 * t);
    sigma = m.update(sigma, testing::make_rate(c - 0.005, -c + 0.002, s), 0.3 * std::sin(3.0 * t),
                     dt, state);
  }
  return sigma;
}

// log2 of the error at 64 steps over the error at 128, each against 2^14 steps.
double observed_order(StressIntegration integration, double dilatancy_deg) {
  const Stress reference = turning_path(integration, dilatancy_deg, 1 << 14);
  return std::log2(distance(turning_path(integration, dilatancy_deg, 64), reference) /
                   distance(turning_path(integration, dilatancy_deg, 128), reference));
}

TEST(DruckerPragerMidpointReturn, IsSecondOrderWhereTheBackwardEulerReturnIsFirst) {
  // Measured: 2.01 and 1.06 at ψ = 10° (2.22 and 0.94 at ψ = 0, where the midpoint's order
  // wanders between 0.75 and 2.2 from one halving to the next); Ortiz & Popov's are 2 and 1.
  EXPECT_GT(observed_order(StressIntegration::MidpointReturn, 10.0), 1.8);
  EXPECT_LT(observed_order(StressIntegration::BackwardEulerReturn, 10.0), 1.4);
  EXPECT_GT(observed_order(StressIntegration::BackwardEulerReturn, 10.0), 0.8);
}

TEST(DruckerPragerMidpointReturn, EndsOnTheCone) {
  const DruckerPrager m = soil(10.0, StressIntegration::MidpointReturn);
  EXPECT_LT(relative_yield(turning_path(StressIntegration::MidpointReturn, 10.0, 64), m), 1e-12);
}

TEST(DruckerPragerMidpointReturn, MatchesTheBackwardEulerReturnWhereTheDeviatorDoesNotTurn) {
  // Pure shear on the surface (σ = −100 kPa, τ on the cone) loaded by ε̇_xy alone, no spin: the
  // trial's deviator is parallel to σⁿ's, so the mean deviator's direction is the trial's and
  // both returns are the same closed form (eq. 7a.3).
  const DruckerPrager be = soil(30.0, StressIntegration::BackwardEulerReturn);
  const DruckerPrager mid = soil(30.0, StressIntegration::MidpointReturn);
  const double tau = be.k_c() + 3e5 * be.alpha_phi();
  const Stress start = testing::make_stress(-1e5, -1e5, -1e5, tau);
  MaterialState be_state, mid_state;
  const Mat2 rate = testing::make_rate(0.0, 0.0, 5e-2);
  const Stress be_out = be.update(start, rate, 0.0, 1e-3, be_state);
  const Stress mid_out = mid.update(start, rate, 0.0, 1e-3, mid_state);
  EXPECT_LT(distance(be_out, mid_out), 1e-9 * tau);
  EXPECT_NEAR(mid_state.plastic_strain, be_state.plastic_strain, 1e-15);
  EXPECT_GT(mid_state.plastic_strain, 0.0);
}

}  // namespace
}  // namespace sphwall
