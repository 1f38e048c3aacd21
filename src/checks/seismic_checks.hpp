// The seismic checks of a wall under its scene's ground motion (docs/method.md §28), from the
// scene alone, beside what the shaken run measures:
//  - the pseudo-static coefficients from the motion's peak towards the backfill's free side,
//    k_h = max(−a_h)/g and k_v = vertical_ratio × k_h (the inertia pushes the wall towards its
//    toe when the ground accelerates the other way), at the g of the schedule when the motion
//    starts;
//  - the dynamic thrust by the trial wedge with k_h W and k_v W (Mononobe–Okabe's K_AE beside
//    it over a planar backfill), and the wall's F_s and F_t under it (eq. 28.5);
//  - the yield coefficient k_y at which F_s = 1, by bisection (the trial wedge at each k_h);
//  - the permanent sliding displacement by Newmark's block with a_y = k_y g, integrated over the
//    motion itself (eq. 28.3), and Richards & Elms's from its peak acceleration and velocity.
#pragma once

#include <optional>

#include "checks/newmark_sliding.hpp"
#include "checks/retained_ground.hpp"
#include "model/effects/ground_motion.hpp"

namespace sphwall {

struct SeismicChecks {
  double gravity = 0.0;                  // g when the motion starts, m/s²
  double horizontal_coefficient = 0.0;   // k_h
  double vertical_coefficient = 0.0;     // k_v
  ThrustOnWall thrust;                   // the dynamic thrust
  double thrust_coefficient = 0.0;       // K_AE of the wedge: 2 E / ((1 − k_v) γ H²)
  std::optional<double> mononobe_okabe;  // K_AE of eq. 28.1, over a planar backfill
  WallStability wall;                    // under k_h, k_v
  std::optional<double> yield_coefficient;  // k_y: F_s(k_y) = 1; 0 when it slides at rest
  double peak_acceleration = 0.0;        // max(−a_h), m/s²
  double peak_velocity = 0.0;            // max |v_g|, m/s, from the motion's integral
  NewmarkResult newmark;                 // with a_y = k_y g, its history at `times`
  std::vector<double> times;             // s, the motion's samples
  double richards_elms = 0.0;            // m
};

SeismicChecks seismic_checks(const RetainedGround& ground, double g, const GroundMotion& motion);

// The yield coefficient of a wall that carries the static thrust (E_h0, E_v0) when the motion
// starts, e.g. the thrust the run's wall carries then, or the checks' at-rest one (docs/method.md
// §28b): the shaking adds to it the trial wedge's dynamic increment ΔE(k) = E(k) − E(0), so
//   F_s(k) = μ ((1 − k_v) G + E_v0 + ΔE_v(k)) / (E_h0 + ΔE_h(k) + k G) = 1     (eq. 28b.1)
// with k_v in the motion's proportion; 0 when F_s(0) ≤ 1, none when F_s(2) > 1.
struct CarriedThrustYield {
  double horizontal = 0.0, vertical = 0.0;  // E_h0, E_v0, N/m
  std::optional<double> yield_coefficient;  // k_y of eq. 28b.1
  NewmarkResult newmark;                    // with a_y = k_y g over the motion
};
CarriedThrustYield carried_thrust_yield(const RetainedGround& ground, double g,
                                        const GroundMotion& motion, double horizontal,
                                        double vertical);

}  // namespace sphwall
