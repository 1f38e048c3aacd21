// Drucker–Prager elastic–perfectly-plastic soil with a non-associated flow rule (docs/method.md §8,
// after Bui, Fukagawa, Sako & Ohno 2008): Jaumann-rate hypo-elasticity with a plastic corrector,
// followed by the return to the yield surface (tension cracking, then stress scaling).
#pragma once

#include <optional>

#include "model/materials/dilatancy_cutoff.hpp"
#include "model/materials/drucker_prager_match.hpp"
#include "model/materials/material.hpp"

namespace sphwall {

// The value of materials.NAME.model that selects this material.
inline constexpr char kDruckerPragerModel[] = "drucker_prager";

class DruckerPrager final : public Material {
 public:
  // The constants α_φ, k_c are matched to φ and c under `match` (docs/method.md §8a); with a
  // cut-off, ψ is mobilised only up to the critical state's plastic dilation (§8b).
  DruckerPrager(double density, ElasticModuli moduli, double friction_angle_rad, double cohesion_pa,
                double dilatancy_angle_rad, StrengthMatch match = StrengthMatch::associated,
                std::optional<DilatancyCutoff> cutoff = std::nullopt);
  std::string_view model() const override { return kDruckerPragerModel; }
  double density() const override { return density_; }
  double wave_speed() const override;
  Stress update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                MaterialState& state) const override;
  // c/F and tan φ/F; ψ kept unless it exceeds the reduced φ, then ψ = φ (docs/method.md §24);
  // the reduced strength is matched as the scene's is.
  bool reduce_strength(double factor) override;

  // Plane-strain Drucker–Prager constants matched to Mohr–Coulomb (docs/method.md §8a).
  double alpha_phi() const { return constants_.alpha_phi; }
  double k_c() const { return constants_.k_c; }
  // The plastic potential's α_ψ = tan ψ / √(9 + 12 tan²ψ), so that the dilation rate in
  // plane-strain flow is ψ's (docs/method.md §8).
  double alpha_psi() const { return constants_.alpha_psi; }
  // The Mohr–Coulomb strength this material has in steady plane-strain flow (eq. 8a.2).
  MohrCoulombStrength plane_strain_strength() const {
    return sphwall::plane_strain_strength(constants_);
  }

 private:
  // The numerator of λ̇ (docs/method.md §8) if the stress (I1, √J2) is on the yield surface,
  // else 0; s:ε̇ and tr(ε̇) from the strain rate. λ̇ = max(N, 0)/(9 α_φ α_ψ K + G).
  double plastic_multiplier_numerator(double i1, double root_j2, double s_dot_rate,
                                      double volumetric_rate) const;
  // The plastic flow of a stress rate: λ̇ and the mobilised α_ψ (both 0 when elastic).
  struct PlasticFlow {
    double multiplier_rate = 0.0;
    double alpha_psi = 0.0;
  };
  // σ̇ at σ: the Jaumann-rate elastic part and, while loading on the surface, the plastic
  // corrector (docs/method.md §8); `flow` gets its λ̇ and α_ψ.
  StressComponents stress_rate(const StressComponents& sigma, const Mat2& strain_rate, double spin,
                               double dt, const MaterialState& state, PlasticFlow& flow) const;
  StressComponents backward_euler_step(const StressComponents& sigma, const Mat2& strain_rate,
                                       double spin, double dt, MaterialState& state) const;
  // eq. 7a.4: the generalised midpoint return (α = ½), in drucker_prager_midpoint_return.cpp.
  StressComponents midpoint_return_step(const StressComponents& sigma, const Mat2& strain_rate,
                                        double spin, double dt, MaterialState& state) const;
  // f within this of 0 counts as on the surface (§8): relative to √J2, |α_φ I1| and k_c.
  double on_surface_tolerance(double i1, double root_j2) const;
  // The α_ψ of a return by Δλ = f/(G + 9 K α_φ α_ψ): the scene's, or with the cut-off of §8b
  // the one whose 3 α_ψ Δλ fits the room left (eq. 8b.3 with Δt N replaced by f).
  double return_alpha_psi(double f, const MaterialState& state) const;
  StressComponents euler_step(const StressComponents& sigma, const Mat2& strain_rate, double spin,
                              double dt, MaterialState& state) const;
  // Bui 2008 return mapping: tension cracking, then deviatoric stress scaling.
  StressComponents return_to_yield_surface(StressComponents stress, MaterialState& state) const;

  double density_;
  ElasticModuli moduli_;
  double shear_;  // G, from moduli_ once
  double bulk_;   // K
  // The scene's strength, which reduce_strength divides.
  double friction_angle_, cohesion_, dilatancy_angle_;
  StrengthMatch match_;
  DruckerPragerConstants constants_;
  double volumetric_strain_limit_;  // ε_v,max of the cut-off (§8b), +∞ without one
};

// Yield function f = √J2 + α_φ I1 − k_c (docs/method.md §8); f < 0 inside the elastic domain.
// J2 = ½ s:s over s_xx, s_yy, s_zz and s_xy (the shear counted twice).
double drucker_prager_yield(const Stress& stress, double alpha_phi, double k_c);

}  // namespace sphwall
