// Sliding, overturning and bearing of a gravity wall under the active thrust (docs/method.md
// §19, §22), the wall a rigid block on a level base, the thrust from the trial wedge:
//   F_s = R_s / E_h,  R_s = μ (G + E_v)
// and, where the base stands on soil, R_s no more than the soil's own shear strength under it,
//   R_s = min(μ V, V tan φ' + c' B'),  B' = b − 2|e|          (eq. 22c.3; EN 1997-1 §6.5.3)
// (a base rougher than the soil slides through the soil just below it; c' over the compressed
// width as in EN 1997-1's undrained form, A' c_u).
//   F_t = (G x0 + E_v (b − z cot α)) / (E_h z)            (paper eq. 31, about the toe)
//   x_R = (G x0 + E_v (b − z cot α) − E_h z) / (G + E_v),  e = b/2 − x_R
// x_R: the base resultant's distance from the toe; e ≤ b/6 keeps the whole base in compression
// (the middle third), with toe and heel pressures (V/b)(1 ± 6e/b); beyond it the base lifts
// and the toe carries 2V/(3 x_R). G the wall's weight, x0 its centroid's distance from the toe,
// E_h, E_v the thrust's parts (towards the toe, downward) at height z on the back.
#pragma once

#include <optional>

#include "checks/trial_wedge.hpp"
#include "model/bodies/wall_spec.hpp"

namespace sphwall {

struct WallBlock {
  double base_width = 0.0;       // b, m
  double back_angle = 0.0;       // α, back to base, rad
  double mass = 0.0;             // per unit length, kg/m: G = mass × g
  double centroid_to_toe = 0.0;  // x0, m
  double base_friction = 0.0;    // μ
  double centroid_height = 0.0;  // y_c above the base, m: where the wall's inertia acts
  // The shear strength of a foundation soil under the base (eq. 22c.3), none on a fixed boundary.
  struct SoilUnderBase {
    double tan_friction = 0.0;  // tan φ'
    double cohesion = 0.0;      // c', Pa
  };
  std::optional<SoilUnderBase> soil_under_base;
};
WallBlock wall_block(const WallSpec& wall);

struct WallStability {
  double weight = 0.0;                             // G, N/m
  double sliding = 0.0;                            // F_s, +∞ without a horizontal thrust
  double sliding_resistance = 0.0;                 // R_s, N/m
  bool slides_through_soil = false;                // R_s is the soil's, not the interface's
  double overturning = 0.0;                        // F_t, +∞ without an overturning moment
  double base_normal = 0.0;                        // V = G + E_v, N/m
  double base_shear = 0.0;                         // E_h, N/m
  double resultant_from_toe = 0.0;                 // x_R, m
  double eccentricity = 0.0;                       // e, m, positive towards the toe
  bool middle_third = false;                       // |e| ≤ b/6
  double toe_pressure = 0.0, heel_pressure = 0.0;  // Pa; +∞ when the resultant leaves the base
};
WallStability wall_stability(const WallBlock& wall, const ThrustOnWall& thrust, double g);

// The same under pseudo-static shaking (docs/method.md §28): the wall's own inertia k_h G
// towards the toe at its centroid's height and its weight (1 − k_v) G, beside the dynamic
// thrust `thrust` (the trial wedge with the same k_h, k_v):
//   F_s = μ ((1 − k_v) G + E_v) / (E_h + k_h G),
//   F_t = ((1 − k_v) G x0 + E_v (b − z cot α)) / (E_h z + k_h G y_c)            (eq. 28.5)
WallStability wall_stability(const WallBlock& wall, const ThrustOnWall& thrust, double g,
                             double horizontal_coefficient, double vertical_coefficient);

}  // namespace sphwall
