#include "model/materials/drucker_prager.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/component.hpp"
#include "model/materials/linear_elastic.hpp"
#include "model/materials/stress_invariants.hpp"

namespace sphwall {

namespace {

// Relative tolerance for "the stress is on the yield surface" (f = 0 in docs/method.md §8). After
// the return mapping f vanishes only up to round-off, a few ulp of the magnitudes of the terms
// that make up f (√J2, α_φ I1, k_c); the tolerance is measured against their sum. 1e-8 is far
// above that round-off and far below any physically meaningful distance from the surface:
// treating a state that close to the surface as yielding changes the stress at that same
// relative level, well under the truncation error of the explicit step.
constexpr double kOnSurfaceRelativeTolerance = 1e-8;

}  // namespace

double drucker_prager_yield(const Stress& stress, double alpha_phi, double k_c) {
  const StressComponents c = components(stress);
  return root_j2_of(deviator_of(c)) + alpha_phi * c.trace() - k_c;
}

DruckerPrager::DruckerPrager(double density, ElasticModuli moduli, double friction_angle_rad,
                             double cohesion_pa, double dilatancy_angle_rad,
                             StrengthMatch match, std::optional<DilatancyCutoff> cutoff)
    : density_(density),
      moduli_(moduli),
      shear_(moduli.shear()),
      bulk_(moduli.bulk()),
      friction_angle_(friction_angle_rad),
      cohesion_(cohesion_pa),
      dilatancy_angle_(dilatancy_angle_rad),
      match_(match),
      constants_(match_mohr_coulomb(friction_angle_rad, cohesion_pa, dilatancy_angle_rad, match)),
      volumetric_strain_limit_(cutoff ? cutoff->volumetric_strain_limit()
                                      : kNoVolumetricStrainLimit) {}

bool DruckerPrager::reduce_strength(double factor) {
  // F = 1 computes nothing: the scene's constants stay bit for bit those of the constructor.
  const double phi =
      factor == 1.0 ? friction_angle_ : std::atan(std::tan(friction_angle_) / factor);
  const double psi = std::min(dilatancy_angle_, phi);
  constants_ = match_mohr_coulomb(phi, cohesion_ / factor, psi, match_);
  return true;
}

double DruckerPrager::wave_speed() const { return std::sqrt(moduli_.p_wave() / density_); }

double DruckerPrager::on_surface_tolerance(double i1, double root_j2) const {
  return kOnSurfaceRelativeTolerance *
         (constants_.k_c + std::abs(constants_.alpha_phi * i1) + root_j2);
}

double DruckerPrager::return_alpha_psi(double f, const MaterialState& state) const {
  const double a_phi = constants_.alpha_phi;
  const double a_psi = constants_.alpha_psi;
  if (a_psi <= 0.0 || volumetric_strain_limit_ == kNoVolumetricStrainLimit) return a_psi;
  const double room = volumetric_strain_limit_ - state.plastic_volumetric_strain;
  if (room <= 0.0) return 0.0;
  if (3.0 * a_psi * f / (shear_ + 9.0 * bulk_ * a_phi * a_psi) > room) {
    return room * shear_ / (3.0 * f - 9.0 * room * a_phi * bulk_);
  }
  return a_psi;
}

double DruckerPrager::plastic_multiplier_numerator(double i1, double root_j2, double s_dot_rate,
                                                   double volumetric_rate) const {
  // At the apex (s = 0) the flow direction s/√J2 is undefined; the return mapping handles it.
  if (root_j2 <= 0.0) return 0.0;
  const double f = root_j2 + constants_.alpha_phi * i1 - constants_.k_c;
  if (f < -on_surface_tolerance(i1, root_j2)) return 0.0;
  // λ̇'s numerator 3 α_φ K tr(ε̇) + (G/√J2) s:ε̇   (docs/method.md §8)
  return 3.0 * constants_.alpha_phi * bulk_ * volumetric_rate + (shear_ / root_j2) * s_dot_rate;
}

StressComponents DruckerPrager::stress_rate(const StressComponents& sigma, const Mat2& strain_rate,
                                            double spin, double dt, const MaterialState& state,
                                            PlasticFlow& flow) const {
  const double G = shear_;
  const double K = bulk_;
  const double exx = strain_rate(0, 0), eyy = strain_rate(1, 1), exy = strain_rate(0, 1);
  const double volumetric = exx + eyy;  // tr(ε̇), ε̇zz = 0
  // Elastic part: Jaumann rotation + 2G ė + K tr(ε̇) I.
  StressComponents rate = elastic_stress_rate(sigma, strain_rate, spin, G, K);

  // Plastic corrector −λ̇ [3K α_ψ I + (G/√J2) s] (docs/method.md §8). I is the 3D identity, so the
  // correction acts on σzz as well. s:ε̇ runs over the in-plane block only (ε̇zz = 0).
  const StressComponents s = deviator_of(sigma);
  const double root_j2 = root_j2_of(s);
  const double s_dot_rate = s.xx * exx + s.yy * eyy + 2.0 * s.xy * exy;
  const double numerator =
      plastic_multiplier_numerator(sigma.trace(), root_j2, s_dot_rate, volumetric);
  flow = {};
  // Loading only (N > 0; unloading is elastic): ψ as far as the critical state allows
  // (docs/method.md §8b; without a cut-off α_ψ itself), λ̇ = N / (9 α_φ α_ψ K + G) (§8).
  if (numerator > 0.0) {
    flow.alpha_psi =
        mobilised_alpha_psi(constants_.alpha_psi, state.plastic_volumetric_strain,
                            volumetric_strain_limit_, numerator, constants_.alpha_phi, K, G, dt);
    flow.multiplier_rate = numerator / (9.0 * constants_.alpha_phi * flow.alpha_psi * K + G);
    const double flow_scale = G / root_j2;
    const double volumetric_flow = 3.0 * K * flow.alpha_psi;
    rate.xx -= flow.multiplier_rate * (volumetric_flow + flow_scale * s.xx);
    rate.yy -= flow.multiplier_rate * (volumetric_flow + flow_scale * s.yy);
    rate.xy -= flow.multiplier_rate * flow_scale * s.xy;
    rate.zz -= flow.multiplier_rate * (volumetric_flow + flow_scale * s.zz);
  }
  return rate;
}

// One forward-Euler step of the rate of docs/method.md §8 and the return to the surface (§7a,
// forward_euler).
StressComponents DruckerPrager::euler_step(const StressComponents& sigma, const Mat2& strain_rate,
                                           double spin, double dt, MaterialState& state) const {
  PlasticFlow flow;
  const StressComponents rate = stress_rate(sigma, strain_rate, spin, dt, state, flow);
  state.plastic_strain += dt * flow.multiplier_rate;
  // ε̇_v^p = tr(λ̇ ∂g/∂σ) = 3 α_ψ λ̇ (docs/method.md §8b)
  state.plastic_volumetric_strain += dt * 3.0 * flow.alpha_psi * flow.multiplier_rate;
  return return_to_yield_surface(advanced(sigma, rate, dt), state);
}

// eq. 7a.3: the elastic trial σ_tr = σ + Δt σ̇^e(σ), then, if f(σ_tr) > 0, the backward-Euler
// return along the plastic potential's gradient at the end point. For the cone that gradient is
// the trial's (the return keeps s's direction and shifts I1), so the return is closed-form:
//   Δλ = f(σ_tr) / (G + 9 K α_φ α_ψ),  σ = σ_tr − Δλ (G s_tr/√J2_tr + 3 K α_ψ I).
// With the critical-state cut-off α_ψ is mobilised so that 3 α_ψ Δλ fits the room left
// (eq. 8b.3 with Δt N replaced by f(σ_tr)). A return that would pass the apex ends there, by
// the tension cracking and scaling of §8.
StressComponents DruckerPrager::backward_euler_step(const StressComponents& sigma,
                                                    const Mat2& strain_rate, double spin,
                                                    double dt, MaterialState& state) const {
  const double G = shear_;
  const double K = bulk_;
  const StressComponents trial =
      advanced(sigma, elastic_stress_rate(sigma, strain_rate, spin, G, K), dt);
  const StressComponents s = deviator_of(trial);
  const double root_j2 = root_j2_of(s);
  const double f = root_j2 + constants_.alpha_phi * trial.trace() - constants_.k_c;
  if (f <= 0.0 || root_j2 <= 0.0) return return_to_yield_surface(trial, state);
  const double a_phi = constants_.alpha_phi;
  const double a_psi = return_alpha_psi(f, state);
  const double multiplier = f / (G + 9.0 * K * a_phi * a_psi);
  const double deviator_scale = 1.0 - multiplier * G / root_j2;
  if (deviator_scale < 0.0) return return_to_yield_surface(trial, state);  // past the apex
  const double mean = trial.trace() / 3.0 - 3.0 * K * a_psi * multiplier;
  state.plastic_strain += multiplier;
  state.plastic_volumetric_strain += 3.0 * a_psi * multiplier;
  return {deviator_scale * s.xx + mean, deviator_scale * s.yy + mean, deviator_scale * s.xy,
          deviator_scale * s.zz + mean};
}

Stress DruckerPrager::update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                             MaterialState& state) const {
  const StressComponents sigma = components(stress);
  if (stress_integration() == StressIntegration::ForwardEuler) {
    return to_stress(euler_step(sigma, strain_rate, spin, dt, state));
  }
  if (stress_integration() == StressIntegration::BackwardEulerReturn) {
    return to_stress(backward_euler_step(sigma, strain_rate, spin, dt, state));
  }
  if (stress_integration() == StressIntegration::MidpointReturn) {
    return to_stress(midpoint_return_step(sigma, strain_rate, spin, dt, state));
  }
  // eq. 7a.2: the rate again at the half-step stress, returned to the surface on a scratch copy
  // of the state; the step and the plastic strains take the midpoint's rate.
  PlasticFlow flow;
  StressComponents rate = stress_rate(sigma, strain_rate, spin, dt, state, flow);
  MaterialState scratch = state;
  const StressComponents half = return_to_yield_surface(advanced(sigma, rate, 0.5 * dt), scratch);
  rate = stress_rate(half, strain_rate, spin, dt, state, flow);
  state.plastic_strain += dt * flow.multiplier_rate;
  state.plastic_volumetric_strain += dt * 3.0 * flow.alpha_psi * flow.multiplier_rate;
  return to_stress(return_to_yield_surface(advanced(sigma, rate, dt), state));
}

StressComponents DruckerPrager::return_to_yield_surface(StressComponents c,
                                                        MaterialState& state) const {
  // (1) Tension cracking (Bui 2008, docs/method.md §8): beyond the apex, −α_φ I1 + k_c < 0, shift
  // the normal stresses by ⅓ (I1 − k_c/α_φ) so that I1 = k_c/α_φ. The apex is at infinity for φ =
  // 0.
  if (constants_.alpha_phi > 0.0 && -constants_.alpha_phi * c.trace() + constants_.k_c < 0.0) {
    const double shift = (c.trace() - constants_.k_c / constants_.alpha_phi) / 3.0;
    c.xx -= shift;
    c.yy -= shift;
    c.zz -= shift;
  }

  // (2) Stress scaling (Bui 2008, docs/method.md §8): if √J2 exceeds the surface radius
  // −α_φ I1 + k_c, scale the deviator s ← r s, r = (−α_φ I1 + k_c)/√J2, keeping the mean stress.
  // After cracking the radius is zero (up to round-off, hence the clamp r ≥ 0), so the deviator
  // vanishes.
  const StressComponents s = deviator_of(c);
  const double root_j2 = root_j2_of(s);
  const double radius = -constants_.alpha_phi * c.trace() + constants_.k_c;
  if (root_j2 > 0.0 && radius < root_j2) {
    const double ratio = std::max(radius, 0.0) / root_j2;
    const double mean = c.trace() / 3.0;
    c = {ratio * s.xx + mean, ratio * s.yy + mean, ratio * s.xy, ratio * s.zz + mean};
    // The scaling lowers √J2 by (1 − r)√J2, which is what a deviatoric plastic flow of
    // Δλ = (1 − r)√J2 / G produces (its stress correction is −Δλ G s/√J2). Counting it keeps the
    // accumulated plastic strain meaningful for particles that yield within one step or crack.
    state.plastic_strain += (1.0 - ratio) * root_j2 / shear_;
  }
  return c;
}

namespace {

void declare(Declarations& m) {
  m.real("friction_angle", "deg", std::nullopt, {0.0, 70.0, false, true},
         "internal friction angle φ (Drucker–Prager)")
      .models = {kDruckerPragerModel};
  m.real("cohesion", "Pa", "0.0", {0.0, 1e9}, "cohesion c (Drucker–Prager)").models = {
      kDruckerPragerModel};
  m.real("dilatancy_angle", "deg", "0.0", {0.0, 70.0, false, true},
         "dilatancy angle ψ of the plastic potential (0: plastically incompressible)")
      .models = {kDruckerPragerModel};
  ParamSpec& match = m.add("strength_match", ParamType::Choice, "-", "\"associated\"",
                           "plane-strain match of the cone to φ and c: associated (Bui et al. "
                           "2008; exact for ψ = φ, weaker for ψ < φ) or flow_rule (exact φ and c "
                           "for the ψ in use) (docs/method.md §8a)");
  match.models = {kDruckerPragerModel};
  for (const auto name : strength_match_names()) match.choices.emplace_back(name);
  m.real(kInitialVoidRatioKey, "-", "0.0", {0.0, 20.0},
         "void ratio e_0 of the soil as built, for the dilatancy cut-off (docs/method.md §8b)")
      .models = {kDruckerPragerModel};
  m.real(kMaximumVoidRatioKey, "-", "0.0", {0.0, 20.0},
         "dilatancy cut-off: ψ → 0 once the plastic dilation takes the void ratio from "
         "initial_void_ratio to this e_max, ε_v,max = ln((1 + e_max)/(1 + e_0)); 0 = no cut-off "
         "(docs/method.md §8b)")
      .models = {kDruckerPragerModel};
}

std::unique_ptr<Material> build(const MaterialSpec& spec) {
  constexpr double deg = std::numbers::pi / 180.0;
  return std::make_unique<DruckerPrager>(
      spec.density, ElasticModuli{spec.youngs_modulus, spec.poisson_ratio},
      spec.friction_angle * deg, spec.cohesion, spec.dilatancy_angle * deg, spec.strength_match,
      dilatancy_cutoff_of(spec.initial_void_ratio, spec.maximum_void_ratio));
}

}  // namespace

MaterialComponent drucker_prager_material() {
  return {.model = kDruckerPragerModel,
          .meaning =
              "elastic–perfectly-plastic Drucker–Prager soil, non-associated flow "
              "(docs/method.md §8)",
          .declare = declare,
          .build = build};
}

}  // namespace sphwall
