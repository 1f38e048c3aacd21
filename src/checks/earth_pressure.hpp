// Earth pressure on a smooth rigid wall (docs/method.md §19): the soil's horizontal thrust while the
// wall is held, against the at-rest ½ K0 γ H² (K0 = 1 − sin φ, Jaky), and once it has moved
// away by 0.001 H to 0.01 H, against Rankine–Bell's active ½ Ka γ (H − z_c)² with the tension
// crack z_c = 2c/(γ√Ka) (Ka = tan²(45° − φ/2); Rankine's ½ Ka γ H² for c = 0), and once it has
// been pushed into the soil by 0.01 H to 0.03 H (a prescribed motion, docs/method.md §11a),
// against Rankine–Bell's passive ½ Kp γ H² + 2c √Kp H (Kp = 1/Ka), φ and c the strength the
// run's soil has (docs/method.md §8a).
#pragma once

#include <nlohmann/json.hpp>

#include "core/time_series.hpp"
#include "model/scene.hpp"

namespace sphwall {

struct EarthPressureFigures {
  double height = 0.0;         // H of the backfill, m
  double unit_weight = 0.0;    // γ, N/m³
  double k0 = 0.0, ka = 0.0;
  double friction_angle = 0.0, cohesion = 0.0;  // the run's soil's, rad and Pa
  double crack_depth = 0.0;                     // z_c, m (0 without cohesion)
  double at_rest_reference = 0.0, active_reference = 0.0;  // N/m
  double at_rest_thrust = 0.0;     // mean over the second half of the hold
  double at_rest_height_ratio = 0.0;  // point of action / H (1/3 for a linear pressure)
  double active_thrust = 0.0;      // mean while 0.001 H ≤ displacement ≤ 0.01 H
  std::size_t active_samples = 0;
  double kp = 0.0, passive_reference = 0.0;  // N/m
  // The wall's friction δ = atan(soil_friction); above 0 on cohesionless soil the passive
  // reference is Lancellotta's (earth_pressure_coefficients.hpp), Rankine's otherwise.
  double wall_friction_angle = 0.0;
  bool passive_by_lancellotta = false;
  double passive_thrust = 0.0;  // mean while 0.01 H ≤ −displacement ≤ 0.03 H
  std::size_t passive_samples = 0;
  double active_base_friction = 0.0;  // the base's friction over the same window, N/m
  // The wall's displacement when its thrust first fell to within 5 % of the window's mean
  // (0: never): how far it moved to mobilise the active state.
  double displacement_to_active = 0.0;
};

EarthPressureFigures measure_earth_pressure(const Scene& scene, int region_index,
                                            const TimeSeries& series);

nlohmann::json to_json(const EarthPressureFigures& f);

}  // namespace sphwall
