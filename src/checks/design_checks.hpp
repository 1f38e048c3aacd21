// Design checks of the scene as built (docs/method.md §19, §22–23), from the scene alone: the
// active thrust of the trial wedge over the real ground behind the wall, the wall's sliding,
// overturning and bearing under it (paper eq. 31 and the middle-third rule), the global
// stability of the slope (Bishop's simplified circles and plane slips), each as a function of
// g: at the gravity levels of the scene's schedule, along it, and the critical g at which each
// factor falls to 1 with the times the schedule reaches it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "checks/at_rest_thrust.hpp"
#include "checks/elastic_ground.hpp"
#include "checks/critical_gravity.hpp"
#include "checks/retained_ground.hpp"
#include "model/scene.hpp"

namespace sphwall {

// Every check at one gravity g (m/s²): the wall under the active thrust and, beside it, under
// the at-rest thrust the run starts from (docs/method.md §22a).
struct ChecksAtGravity {
  double gravity = 0.0;
  ThrustOnWall thrust;
  WallStability wall;
  ThrustOnWall at_rest_thrust;
  WallStability at_rest_wall;
  SlopeSafety slope;
  // EN 1997-1 Annex D under each (§22c), when the wall stands on soil.
  std::optional<BearingResistance> bearing, at_rest_bearing;
};
ChecksAtGravity checks_at(const RetainedGround& ground, double g);

struct DesignChecks {
  RetainedGround ground;
  std::vector<std::string> messages;    // the ground's problems and notes, then the findings
  double unit_gravity = 0.0;            // 1 g of the schedule, m/s²
  double design_gravity = 0.0;          // its largest g, m/s²
  std::optional<double> coulomb_ka;     // for a planar backfill, when the closed form has one
  ChecksAtGravity design;               // at design_gravity
  std::vector<ChecksAtGravity> levels;  // at each g the schedule's points name, ascending
  std::vector<ChecksAtGravity> curve;   // from its least to its largest g
  CriticalGravity sliding, overturning, slope;
  // The same under the at-rest thrust: without surcharge every force of F_s and F_t scales with
  // g, so these factors are the same at every g and have no critical g (docs/method.md §22a).
  CriticalGravity at_rest_sliding, at_rest_overturning;
  // Bearing (§22c): R/V falls with g where the soil's cohesion carries part of R.
  CriticalGravity bearing, at_rest_bearing;
  double sliding_minimum = 0.0, overturning_minimum = 0.0;
  // The at-rest thrust of the elastic ground as built at design_gravity (§22b): the wall
  // frictional at its soil friction (the run's), bonded and frictionless, and the wall under each.
  ElasticWallThrust elastic_frictional, elastic_rough, elastic_smooth;
  WallStability elastic_frictional_wall, elastic_rough_wall, elastic_smooth_wall;
  double elastic_element_size = 0.0;  // m

  bool computed() const { return ground.usable(); }
};

// The checks of `wall` against the scene's ground behind it (nothing but the messages when the
// ground gives none); `curve_points` values of g along the schedule.
DesignChecks design_checks(const Scene& scene, const WallSpec& wall, int curve_points = 9);

}  // namespace sphwall
