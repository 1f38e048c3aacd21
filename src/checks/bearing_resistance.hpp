// Bearing resistance of the soil under a wall's base (docs/method.md §22c), EN 1997-1 Annex D
// for a strip, at the strength the run's soil has:
//   drained:   R/A' = c' N_c i_c + q' N_q i_q + ½ γ' B' N_γ i_γ                      (eq. 22c.1)
//              N_q = e^{π tan φ} tan²(45° + φ/2), N_c = (N_q − 1) cot φ, N_γ = 2 (N_q − 1) tan φ,
//              i_q = [1 − H/(V + A' c cot φ)]², i_γ = [1 − H/(V + A' c cot φ)]³,
//              i_c = i_q − (1 − i_q)/(N_c tan φ);
//   undrained (φ = 0): R/A' = (π + 2) c i_c + q, i_c = ½ [1 + √(1 − H/(A' c))]      (eq. 22c.2)
// with B' = B − 2|e| the effective width (A' = B' per metre of a strip), e the eccentricity of
// the base's resultant, V and H its normal and tangential parts, q the overburden beside the
// base. Shape factors are 1 for a strip; Annex D has no depth or ground-slope factors.
#pragma once

#include <optional>
#include <string>

#include "checks/wall_stability.hpp"
#include "model/scene.hpp"

namespace sphwall {

// The soil the base stands on.
struct FoundationSoil {
  std::string material;
  double friction_angle = 0.0;   // φ, rad (the run's strength)
  double cohesion = 0.0;         // c, Pa
  double density = 0.0;          // ρ, kg/m³: γ = ρ g at each g
  double overburden_depth = 0.0; // D: the soil above the base's level beside the toe, m
};

struct BearingResistance {
  bool drained = true;  // false: φ = 0, eq. 22c.2
  double effective_width = 0.0;  // B', m (0: the resultant leaves the base)
  double n_q = 0.0, n_c = 0.0, n_gamma = 0.0;
  double i_q = 0.0, i_c = 0.0, i_gamma = 0.0;
  double resistance = 0.0;  // R, N/m
  double factor = 0.0;      // R/V
};

// Annex D's bearing factors for φ (rad), φ > 0.
struct BearingFactors {
  double n_q, n_c, n_gamma;
};
BearingFactors bearing_factors(double friction_angle);

// R and R/V for a strip of width `base_width` under the base resultant of `wall` at g (m/s²).
BearingResistance bearing_resistance(double base_width, const WallStability& wall,
                                     const FoundationSoil& soil, double g);

// The soil region under the middle of the wall's base, if the wall stands on one (not on a
// fixed boundary), with the strength the run's material has.
std::optional<FoundationSoil> foundation_under(const Scene& scene, const WallSpec& wall);

}  // namespace sphwall
