// A rigid wall as the scene describes it ([walls.NAME]): its parameters are declared here, once,
// and read from its validated table.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "config/parameters.hpp"
#include "config/section.hpp"
#include "core/types.hpp"

namespace sphwall {

struct WallSpec {
  std::string name;
  Vec2 heel;
  double height{};
  double base_width{};
  double top_width{};
  double density{};
  double base_friction{};
  double soil_friction{};
  double soil_adhesion{};  // c_w, Pa
  double base_adhesion{};  // Pa, on a soil foundation
  std::string motion;
  double release_time{};
  double zero_time{};
  double contact_distance_over_dx{};
  double tilt{};            // deg, initial, about the heel; positive leaning forward
  double contact_period{};  // s, 0: automatic
  double backfill_slope{};  // deg, design checks only
  Vec2 initial_velocity = Vec2::Zero();  // m/s, of the centre of mass when released
  // motion = "prescribed" (docs/method.md §11a): the pivot's velocity and the rotation rate.
  std::vector<std::pair<double, double>> velocity_x, velocity_y, rotation_rate;
  std::string pivot;  // heel, toe or centre_of_mass
  SourceLocation where;
};

// The keys of a [walls.NAME] table.
void declare_wall_parameters(Declarations& walls);

// The wall's initial angle (counter-clockwise, rad) and its polygon as placed: the shape
// rotated by the initial tilt about the heel (heel, toe, front top, back top).
double initial_angle(const WallSpec& w);
std::vector<Vec2> initial_outline(const WallSpec& w);

// A wall from its validated table; geometric mistakes are added to `errors`.
WallSpec read_wall_spec(const Section& table, std::vector<Diagnostic>& errors);

}  // namespace sphwall
