#include "checks/seismic_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "checks/earth_pressure_coefficients.hpp"

namespace sphwall {

namespace {

// The motion's horizontal inertia a(t) = −a_h(t) sampled over its duration: a record at its own
// samples, a built-in motion 400 times a period (linear between, as eq. 28.3 integrates).
void sample(const GroundMotion& m, std::vector<double>& t, std::vector<double>& a) {
  if (m.kind == GroundMotion::Kind::Record) {
    for (std::size_t k = 0; k < m.times.size(); ++k) {
      t.push_back(m.start + m.times[k]);
      a.push_back(-m.values[k]);
    }
    return;
  }
  const double step = 1.0 / (400.0 * m.frequency);
  const int n = static_cast<int>(std::ceil((m.end() - m.start) / step));
  for (int k = 0; k <= n; ++k) {
    t.push_back(m.start + k * step);
    a.push_back(-m.at(t.back()).x());
  }
}

WedgeProblem shaken(const WedgeProblem& wedge, double kh, double kv) {
  WedgeProblem p = wedge;
  p.seismic_horizontal = kh;
  p.seismic_vertical = kv;
  return p;
}

double sliding_factor(const RetainedGround& ground, double g, double kh, double kv) {
  const ThrustOnWall t = thrust_on_wall(shaken(ground.wedge, kh, kv), g);
  return wall_stability(ground.wall, t, g, kh, kv).sliding;
}

// k_y by bisection on F_s(k) − 1 over [0, 2]: 0 when it slides at k = 0, none past 2.
template <class Factor>
std::optional<double> yield_by_bisection(Factor sliding) {
  const auto excess = [&](double k) { return sliding(k) - 1.0; };
  if (excess(0.0) <= 0.0) return 0.0;
  if (excess(2.0) >= 0.0) return std::nullopt;
  double low = 0.0, high = 2.0;
  while (high - low > 1e-6) {
    const double mid = 0.5 * (low + high);
    (excess(mid) > 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace

CarriedThrustYield carried_thrust_yield(const RetainedGround& ground, double g,
                                        const GroundMotion& motion, double horizontal,
                                        double vertical) {
  CarriedThrustYield c{horizontal, vertical, std::nullopt, {}};
  const double ratio = motion.vertical_ratio;
  const ActiveThrust still = thrust_on_wall(shaken(ground.wedge, 0.0, 0.0), g).thrust;
  const double weight = ground.wall.mass * g, mu = ground.wall.base_friction;
  // eq. 28b.1
  const auto sliding = [&](double k) {
    const ActiveThrust t = thrust_on_wall(shaken(ground.wedge, k, ratio * k), g).thrust;
    const double normal = (1.0 - ratio * k) * weight + vertical + (t.vertical - still.vertical);
    const double shear = horizontal + (t.horizontal - still.horizontal) + k * weight;
    // On soil no more than the soil's strength under the base (eq. 22c.3), its cohesion over
    // the whole base: the carried thrust has no point of application to give B'.
    double resistance = mu * normal;
    if (const auto& soil = ground.wall.soil_under_base) {
      resistance = std::min(resistance, normal * soil->tan_friction +
                                            soil->cohesion * ground.wall.base_width);
    }
    return shear > 0.0 ? resistance / shear : std::numeric_limits<double>::infinity();
  };
  c.yield_coefficient = yield_by_bisection(sliding);
  if (c.yield_coefficient && *c.yield_coefficient > 0.0) {
    std::vector<double> t, a;
    sample(motion, t, a);
    c.newmark = newmark_sliding(t, a, *c.yield_coefficient * g);
  }
  return c;
}

SeismicChecks seismic_checks(const RetainedGround& ground, double g, const GroundMotion& motion) {
  SeismicChecks c;
  c.gravity = g;
  std::vector<double> t, a;
  sample(motion, t, a);
  for (double x : a) c.peak_acceleration = std::max(c.peak_acceleration, x);
  double v = 0.0;  // the ground's velocity, by the trapezoid rule
  for (std::size_t k = 1; k < t.size(); ++k) {
    v += 0.5 * (a[k] + a[k - 1]) * (t[k] - t[k - 1]);
    c.peak_velocity = std::max(c.peak_velocity, std::abs(v));
  }
  c.horizontal_coefficient = c.peak_acceleration / g;
  c.vertical_coefficient = motion.vertical_ratio * c.horizontal_coefficient;
  const double kh = c.horizontal_coefficient, kv = c.vertical_coefficient;
  c.thrust = thrust_on_wall(shaken(ground.wedge, kh, kv), g);
  const double h = ground.wedge.retained_height();
  const double gamma = ground.wedge.soil.density * g;
  if (h > 0.0 && kv < 1.0) c.thrust_coefficient = 2.0 * c.thrust.thrust.thrust / ((1.0 - kv) * gamma * h * h);
  if (ground.planar_backfill) {
    const auto k = mononobe_okabe_kae(ground.wedge.soil.friction_angle, ground.wedge.wall_friction,
                                      ground.wedge.back_angle(), ground.backfill_slope, kh, kv);
    if (k.ka) c.mononobe_okabe = *k.ka;
  }
  c.wall = wall_stability(ground.wall, c.thrust, g, kh, kv);
  c.times = t;
  // k_y by bisection on F_s(k) − 1 over [0, 2], with k_v in the motion's proportion.
  const double ratio = motion.vertical_ratio;
  c.yield_coefficient =
      yield_by_bisection([&](double k) { return sliding_factor(ground, g, k, ratio * k); });
  if (c.yield_coefficient && *c.yield_coefficient > 0.0) {
    const double yield = *c.yield_coefficient * g;
    c.newmark = newmark_sliding(t, a, yield);
    c.richards_elms = richards_elms_displacement(c.peak_acceleration, c.peak_velocity, yield);
  }
  return c;
}

}  // namespace sphwall
