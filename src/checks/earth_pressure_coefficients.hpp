// Closed-form active earth pressure (docs/method.md §22), the references the trial wedge
// reduces to: Rankine's for a level backfill behind a smooth vertical back, Coulomb's for a
// planar backfill. Angles in radians.
#pragma once

#include <optional>
#include <string>

namespace sphwall {

// Rankine: K_a = tan²(45° − φ/2).
double rankine_ka(double friction_angle);

// Rankine's active thrust with cohesion on a smooth vertical back of height H, the tension zone
// carrying nothing: ½γH²K_a − 2cH√K_a + 2c²/γ = ½K_aγ(H − z_c)² for H > z_c = 2c/(γ√K_a),
// else 0.
double rankine_active_thrust(double unit_weight, double height, double friction_angle,
                             double cohesion);

// Lancellotta's (2002, Géotechnique 52(8), 617–619) passive coefficient of the horizontal
// thrust on a vertical wall with friction δ behind a level cohesionless backfill, from the
// lower-bound stress field:
//   K_p = [cos δ / (1 − sin φ)] [cos δ + √(sin²φ − sin²δ)] e^{2θ tan φ},
//   2θ = asin(sin δ / sin φ) + δ,
// Rankine's (1 + sin φ)/(1 − sin φ) at δ = 0. Needs 0 ≤ δ ≤ φ.
double lancellotta_kp(double friction_angle, double wall_friction_angle);

// Coulomb's K_a of a planar backfill at β above the horizontal behind a plane back at α to the
// base (90°: vertical; less: leaning towards the toe, the soil overhanging it) with wall
// friction δ:
//   K_a = sin²(α + φ) / {sin²α sin(α − δ) [1 + √(sin(φ + δ) sin(φ − β) / (sin(α − δ) sin(α +
//   β)))]²}
// so that E_a = ½ K_a γ H², H the vertical height of the back. None, with the reason, when the
// closed form has no solution: β > φ (the backfill cannot stand at that slope without
// cohesion), or a geometry outside 0 < α − δ, α + β < 180°.
struct CoulombKa {
  std::optional<double> ka;
  std::string message;  // why there is none
};
CoulombKa coulomb_ka(double friction_angle, double wall_friction, double back_angle,
                     double backfill_slope);

// Mononobe–Okabe's K_AE (Okabe 1926, Mononobe & Matsuo 1929; Eurocode 8 Part 5, Annex E,
// eq. E.2 for β ≤ φ − θ): Coulomb's wedge under the pseudo-static body force of the coefficients
// k_h (horizontal, towards the wall) and k_v (upward), i.e. gravity turned by
// θ = atan(k_h / (1 − k_v)) and scaled by (1 − k_v) (docs/method.md §28):
//   K_AE = sin²(α + φ − θ) / {cos θ sin²α sin(α − δ − θ) [1 + √(sin(φ + δ) sin(φ − β − θ) /
//          (sin(α − δ − θ) sin(α + β)))]²},     E_AE = ½ K_AE (1 − k_v) γ H²   (eq. 28.1)
// None, with the reason, when φ − β − θ < 0 (no wedge can be held: the soil flows) or the
// geometry is outside the form.
CoulombKa mononobe_okabe_kae(double friction_angle, double wall_friction, double back_angle,
                             double backfill_slope, double horizontal_coefficient,
                             double vertical_coefficient);

}  // namespace sphwall
