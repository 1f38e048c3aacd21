// What the limit-equilibrium checks read from a scene for one wall (docs/method.md §22): the
// ground profile behind it from the soil regions (the upper boundary of the soil from the
// wall's back to the back of the soil), the soil's strength, the surcharges, and the wall as a
// block. From the scene alone: no particle, no run.
#pragma once

#include "checks/bearing_resistance.hpp"

#include "model/soil_strength.hpp"

#include <optional>
#include <string>
#include <vector>

#include "checks/slope_stability.hpp"
#include "checks/trial_wedge.hpp"
#include "checks/wall_stability.hpp"
#include "model/scene.hpp"

namespace sphwall {

// A water table (a level, m). No scene declares one yet: the checks refuse one when it is.
struct GroundWater {
  double level = 0.0;
};
// The scene's water table, if it declares one (a [water_table] table with a `level`).
std::optional<GroundWater> declared_ground_water(const Scene& scene);

struct RetainedGround {
  // Why no check can be made (empty: the checks can run), and the assumptions taken.
  std::vector<std::string> problems;
  std::vector<std::string> notes;
  std::string soil_material;
  // The soil's strength as the scene gives it and as the run's material has it; the checks use
  // the run's (docs/method.md §8a).
  SoilStrengths soil_strengths;
  // K0 of the run's initial stress (model/initial_stress), for the at-rest thrust (§22a).
  double at_rest_coefficient = 0.0;
  WedgeProblem wedge;  // the wall's back from the heel to where it meets the surface
  SlopeProblem slope;  // the soil from its back to the wall's back
  WallBlock wall;
  Vec2 heel = Vec2::Zero();
  // The surface behind the wall is one plane at `backfill_slope` (rad) above the horizontal.
  bool planar_backfill = false;
  double backfill_slope = 0.0;

  // The soil the wall's base stands on (bearing_resistance.hpp); none on a fixed boundary.
  std::optional<FoundationSoil> foundation;

  bool usable() const { return problems.empty(); }
};

RetainedGround retained_ground(const Scene& scene, const WallSpec& wall);
RetainedGround retained_ground(const Scene& scene, const WallSpec& wall,
                               const std::optional<GroundWater>& water);

}  // namespace sphwall
