// The generalised midpoint return of Drucker–Prager's cone, α = ½ (docs/method.md §7a,
// eq. 7a.4; Ortiz & Popov 1985, Int. J. Numer. Meth. Eng. 21, 1561; Simo & Hughes 1998,
// Computational Inelasticity, §3.6): the flow direction and the Jaumann terms taken at the
// step's mean stress rather than at its end, which makes the step second order on a material
// point whose flow direction turns, where the backward-Euler return (eq. 7a.3) is first order.
// In an SPH flow, whose deviators turn by tens of degrees within a step near the apex, its error
// is 10–48 times eq. 7a.3's (docs/performance.md, "The order in Δt"): a scene option, not the default.
#include <algorithm>
#include <cmath>

#include "model/materials/drucker_prager.hpp"
#include "model/materials/linear_elastic.hpp"
#include "model/materials/stress_invariants.hpp"

namespace sphwall {

namespace {

// Fixed-point passes over the mean stress after the backward-Euler estimate. The estimate's
// direction is off by O(Δt); each pass multiplies that by O(Δt), so two passes leave the stress
// an O(Δt³) from the midpoint rule's, below the rule's own local error.
constexpr int kMidpointPasses = 2;

// Newton's method on the crossing stops once ξ moves less than this (ξ is O(1)), or after this
// many iterations (it converges quadratically: a handful is the usual).
constexpr double kCrossingTolerance = 1e-13;
constexpr int kCrossingIterations = 30;

// Where along σⁿ → σ_tr (0 ≤ ξ ≤ 1) the elastic path meets the cone f = 0, for f(σⁿ) < 0 <
// f(σ_tr). f is convex along the path, so Newton's method from ξ = 1 falls monotonically onto
// the root.
double yield_crossing(const StressComponents& start, const StressComponents& trial, double alpha_phi,
                      double k_c) {
  const StressComponents s0 = deviator_of(start);
  const StressComponents ds = deviator_of({trial.xx - start.xx, trial.yy - start.yy,
                                           trial.xy - start.xy, trial.zz - start.zz});
  const double i1_0 = start.trace();
  const double di1 = trial.trace() - i1_0;
  double xi = 1.0;
  for (int i = 0; i < kCrossingIterations; ++i) {
    const StressComponents s = {s0.xx + xi * ds.xx, s0.yy + xi * ds.yy, s0.xy + xi * ds.xy,
                                s0.zz + xi * ds.zz};
    const double root_j2 = root_j2_of(s);
    if (root_j2 <= 0.0) break;
    const double f = root_j2 + alpha_phi * (i1_0 + xi * di1) - k_c;
    const double slope = j2_inner(s, ds) / root_j2 + alpha_phi * di1;
    if (slope <= 0.0) break;
    const double next = xi - f / slope;
    if (!(std::abs(next - xi) > kCrossingTolerance)) {
      xi = next;
      break;
    }
    xi = next;
  }
  return std::min(std::max(xi, 0.0), 1.0);
}

}  // namespace

// eq. 7a.4: σⁿ⁺¹ = σ_tr − Δλ [G d + 3K α_ψ I] with f(σⁿ⁺¹) = 0, where d = s_m/√J2(s_m) is the
// direction of the mean deviator s_m of σ_c and σⁿ⁺¹, σ_c the point where the step meets the cone
// (σⁿ itself when σⁿ is on it), and the trial's Jaumann terms are taken at ½(σⁿ + σⁿ⁺¹). With
// x = G Δλ, β = 9 K α_φ α_ψ / G, R_tr = k_c − α_φ I1_tr and q = ⟨s_tr, d⟩, the consistency
// √J2(s_tr − x d) = R_tr + β x is the quadratic (1 − β²) x² − 2 (q + β R_tr) x + J2_tr − R_tr² = 0,
// whose smaller root is the return (for d = s_tr/√J2_tr it is eq. 7a.3's x = f_tr/(1 + β)).
StressComponents DruckerPrager::midpoint_return_step(const StressComponents& sigma,
                                                     const Mat2& strain_rate, double spin,
                                                     double dt, MaterialState& state) const {
  const double G = shear_;
  const double K = bulk_;
  const double a_phi = constants_.alpha_phi;
  const double k_c = constants_.k_c;
  MaterialState estimate_state = state;
  StressComponents end = backward_euler_step(sigma, strain_rate, spin, dt, estimate_state);
  if (root_j2_of(deviator_of(end)) <= 0.0) {  // at the apex (§8's cracking and scaling): kept
    state = estimate_state;
    return end;
  }
  const double root_j2_n = root_j2_of(deviator_of(sigma));
  const bool starts_on_surface = root_j2_n + a_phi * sigma.trace() - k_c >=
                                 -on_surface_tolerance(sigma.trace(), root_j2_n);
  double multiplier = 0.0;
  double a_psi = 0.0;
  for (int pass = 0; pass < kMidpointPasses; ++pass) {
    const StressComponents trial =
        advanced(sigma, elastic_stress_rate(average(sigma, end), strain_rate, spin, G, K), dt);
    const StressComponents s_tr = deviator_of(trial);
    const double root_j2_tr = root_j2_of(s_tr);
    const double f_tr = root_j2_tr + a_phi * trial.trace() - k_c;
    if (f_tr <= 0.0) {  // elastic over the whole step
      end = trial;
      multiplier = 0.0;
      continue;
    }
    StressComponents start = sigma;
    if (!starts_on_surface) {
      const double xi = yield_crossing(sigma, trial, a_phi, k_c);
      start = {sigma.xx + xi * (trial.xx - sigma.xx), sigma.yy + xi * (trial.yy - sigma.yy),
               sigma.xy + xi * (trial.xy - sigma.xy), sigma.zz + xi * (trial.zz - sigma.zz)};
    }
    const StressComponents s_m = deviator_of(average(start, end));
    const double root_j2_m = root_j2_of(s_m);
    if (root_j2_m <= 0.0) {  // no direction: the backward-Euler step
      state = estimate_state;
      return end;
    }
    const StressComponents d = scaled(s_m, 1.0 / root_j2_m);
    a_psi = return_alpha_psi(f_tr, state);
    const double beta = 9.0 * K * a_phi * a_psi / G;
    const double radius_tr = k_c - a_phi * trial.trace();
    const double q = j2_inner(s_tr, d);
    const double b = q + beta * radius_tr;
    const double c = root_j2_tr * root_j2_tr - radius_tr * radius_tr;
    const double discriminant = b * b - (1.0 - beta * beta) * c;
    if (b <= 0.0 || discriminant < 0.0) {  // no return along d: the backward-Euler step
      state = estimate_state;
      return end;
    }
    const double x = c / (b + std::sqrt(discriminant));  // the smaller root, without cancellation
    const StressComponents s_end = {s_tr.xx - x * d.xx, s_tr.yy - x * d.yy, s_tr.xy - x * d.xy,
                                    s_tr.zz - x * d.zz};
    if (x < 0.0 || radius_tr + beta * x < 0.0 || j2_inner(s_end, d) <= 0.0) {
      state = estimate_state;  // past the apex, where the backward-Euler step ends at the apex
      return end;
    }
    multiplier = x / G;
    const double mean = trial.trace() / 3.0 - 3.0 * K * a_psi * multiplier;
    end = {s_end.xx + mean, s_end.yy + mean, s_end.xy, s_end.zz + mean};
  }
  state.plastic_strain += multiplier;
  state.plastic_volumetric_strain += 3.0 * a_psi * multiplier;
  return end;
}

}  // namespace sphwall
