#include "checks/design_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "checks/earth_pressure_coefficients.hpp"
#include "model/effects/gravity.hpp"

namespace sphwall {

namespace {

// The at-rest thrust the run starts from, at g (docs/method.md §22a).
ThrustOnWall at_rest_of(const RetainedGround& ground, double g) {
  return at_rest_thrust(ground.wedge, ground.at_rest_coefficient, g);
}

}  // namespace

ChecksAtGravity checks_at(const RetainedGround& ground, double g) {
  ChecksAtGravity c;
  c.gravity = g;
  c.thrust = thrust_on_wall(ground.wedge, g);
  c.wall = wall_stability(ground.wall, c.thrust, g);
  c.at_rest_thrust = at_rest_of(ground, g);
  c.at_rest_wall = wall_stability(ground.wall, c.at_rest_thrust, g);
  c.slope = slope_safety(ground.slope, g);
  if (ground.foundation) {
    c.bearing = bearing_resistance(ground.wall.base_width, c.wall, *ground.foundation, g);
    c.at_rest_bearing =
        bearing_resistance(ground.wall.base_width, c.at_rest_wall, *ground.foundation, g);
  }
  return c;
}

namespace {

// The gravity levels the schedule's points name, ascending and distinct (m/s²).
std::vector<double> schedule_levels(const GravitySchedule& schedule) {
  std::vector<double> levels;
  for (const auto& [t, factor] : schedule.factors) levels.push_back(factor * schedule.acceleration);
  if (levels.empty()) levels.push_back(schedule.acceleration);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-12 * (a + b); }),
               levels.end());
  return levels;
}

std::string degrees(double radians) {
  return fmt::format("{:.3g}°", radians * 180.0 / std::numbers::pi);
}

}  // namespace

DesignChecks design_checks(const Scene& scene, const WallSpec& wall, int curve_points) {
  DesignChecks d;
  d.ground = retained_ground(scene, wall);
  d.ground.foundation = foundation_under(scene, wall);
  if (d.ground.foundation) {  // sliding through the soil under the base (eq. 22c.3)
    d.ground.wall.soil_under_base = WallBlock::SoilUnderBase{
        std::tan(d.ground.foundation->friction_angle), d.ground.foundation->cohesion};
  }
  d.messages = d.ground.problems;
  d.messages.insert(d.messages.end(), d.ground.notes.begin(), d.ground.notes.end());
  d.sliding_minimum = scene.sliding_minimum;
  d.overturning_minimum = scene.overturning_minimum;
  const GravitySchedule schedule = gravity_schedule(scene);
  d.unit_gravity = schedule.acceleration > 0.0 ? schedule.acceleration : 9.81;
  d.design_gravity = schedule.peak() > 0.0 ? schedule.peak() : d.unit_gravity;
  if (!d.computed()) return d;
  const RetainedGround& ground = d.ground;

  if (ground.planar_backfill && ground.wedge.soil.cohesion <= 0.0) {
    const CoulombKa closed =
        coulomb_ka(ground.wedge.soil.friction_angle, ground.wedge.wall_friction,
                   ground.wedge.back_angle(), ground.backfill_slope);
    d.coulomb_ka = closed.ka;
    if (!closed.ka) d.messages.push_back(closed.message);
  }

  d.design = checks_at(ground, d.design_gravity);
  // The elastic ground's at-rest thrust (§22b), at elements of 1/40 of the retained height
  // (the paper wall's E_h within 0.01 % of 1/80's).
  d.elastic_element_size = 0.025 * std::max(ground.wedge.retained_height(), 1e-3);
  const int divisions = divisions_for(scene, d.elastic_element_size);
  const auto wall_under = [&](const ElasticWallThrust& e) {
    ThrustOnWall t;
    t.thrust.horizontal = e.horizontal;
    t.thrust.vertical = e.vertical;
    t.application_height = e.application_height;
    return wall_stability(ground.wall, t, d.design_gravity);
  };
  d.elastic_rough = elastic_at_rest_thrust(scene, wall, d.design_gravity, divisions);
  d.elastic_smooth =
      elastic_at_rest_thrust(scene, wall, d.design_gravity, divisions, WallContact::Smooth);
  d.elastic_frictional =
      elastic_at_rest_thrust(scene, wall, d.design_gravity, divisions, WallContact::Frictional);
  if (d.elastic_frictional.computed) d.elastic_frictional_wall = wall_under(d.elastic_frictional);
  if (d.elastic_rough.computed) d.elastic_rough_wall = wall_under(d.elastic_rough);
  if (d.elastic_smooth.computed) d.elastic_smooth_wall = wall_under(d.elastic_smooth);
  for (const double g : schedule_levels(schedule)) d.levels.push_back(checks_at(ground, g));
  const double lowest = d.levels.front().gravity, highest = d.levels.back().gravity;
  const int points = highest > lowest ? std::max(2, curve_points) : 1;
  for (int k = 0; k < points; ++k) {
    const double g = points == 1 ? lowest : lowest + (highest - lowest) * k / (points - 1);
    d.curve.push_back(checks_at(ground, g));
  }

  const ActiveThrust& critical = d.design.thrust.thrust;
  if (!critical.found) {
    d.messages.push_back(
        "no plane slip surface from the wall's heel meets the ground surface before the back of "
        "the soil: no active thrust could be found");
  } else if (critical.at_back_limit) {
    d.messages.push_back(fmt::format(
        "the critical slip plane ({} from the heel) is the flattest that meets the surface "
        "before the back of the soil at x = {:g} m: the backfill does not stand by itself "
        "and the thrust depends on where the soil ends",
        degrees(critical.slip_angle), ground.wedge.surface.back().x()));
  }
  if (!d.design.slope.found) {
    d.messages.push_back("no slip surface of the slope lies within the soil: no slope factor");
  }

  // Every factor as a function of g, searched from 0.05 g to 20 g (or twice the design g).
  const double from = 0.05 * d.unit_gravity;
  const double to = std::max(20.0 * d.unit_gravity, 2.0 * d.design_gravity);
  const auto on_wall = [&](double g) {
    const ThrustOnWall t = thrust_on_wall(ground.wedge, g);
    return wall_stability(ground.wall, t, g);
  };
  d.sliding = critical_gravity(
      [&](double g) {
        if (ground.wall.soil_under_base) return on_wall(g).sliding;  // B' needs the point
        ThrustOnWall t;
        t.thrust = active_thrust(ground.wedge, g);  // on a fixed base no point of application
        return wall_stability(ground.wall, t, g).sliding;
      },
      from, to);
  d.overturning = critical_gravity([&](double g) { return on_wall(g).overturning; }, from, to);
  d.slope = critical_gravity(
      [&](double g) {
        const SlopeSafety s = slope_safety(ground.slope, g);
        return s.found ? s.factor : std::nan("");
      },
      from, to, 16, 1e-4);
  const auto at_rest = [&](double g) {
    return wall_stability(ground.wall, at_rest_of(ground, g), g);
  };
  d.at_rest_sliding = critical_gravity([&](double g) { return at_rest(g).sliding; }, from, to);
  d.at_rest_overturning =
      critical_gravity([&](double g) { return at_rest(g).overturning; }, from, to);
  if (ground.foundation) {
    const auto bearing_at = [&](double g, bool at_rest_load) {
      const WallStability w = at_rest_load ? at_rest(g) : on_wall(g);
      return bearing_resistance(ground.wall.base_width, w, *ground.foundation, g).factor;
    };
    d.bearing = critical_gravity([&](double g) { return bearing_at(g, false); }, from, to);
    d.at_rest_bearing = critical_gravity([&](double g) { return bearing_at(g, true); }, from, to);
  }
  for (CriticalGravity* c : {&d.sliding, &d.overturning, &d.slope, &d.at_rest_sliding,
                             &d.at_rest_overturning, &d.bearing, &d.at_rest_bearing}) {
    if (c->gravity) c->times = times_reaching(schedule, *c->gravity, scene.end_time);
  }
  return d;
}

}  // namespace sphwall
