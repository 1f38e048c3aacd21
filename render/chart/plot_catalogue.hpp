// The time-series plots a run gets in OUT/plots/: which series.csv column, in which unit.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "contract/run_folder.hpp"

namespace sphwall::render {

struct PlotSpec {
  std::string file;  // in OUT/plots/
  std::string title;
  std::string column;       // series.csv column name
  std::string column_unit;  // its unit as the header gives it
  double factor = 1.0;      // column unit → plotted unit
  std::string axis_title;   // of the vertical axis, with the plotted unit
  // A logarithmic vertical axis over this range (low > 0); values outside it are drawn at its
  // ends, a value that is not a number at its low end.
  std::optional<std::pair<double, double>> log_range = std::nullopt;
};

// Wall displacement, tilt and thrust (present only for runs with a wall), gravity, kinetic
// energy and, in a quasi-static stage, the unbalanced-force ratio (docs/method.md §15a), each
// against time. Inline: the reports read it without linking the renderer.
inline std::vector<PlotSpec> plot_catalogue() {
  const contract::WallColumns wall = contract::wall_columns(0);
  namespace column = contract::column;
  return {
      {"wall_displacement.png", "Wall horizontal displacement", wall.dx, "m", 1e3,
       "displacement u_x [mm]"},
      {"wall_tilt.png", "Wall tilt (+ leaning forward)", wall.tilt, "deg", 1.0, "tilt [deg]"},
      {"wall_thrust.png", "Horizontal soil thrust on the wall", wall.thrust_x, "N/m", 1e-3,
       "thrust T_x [kN/m]"},
      {"gravity.png", "Gravity", column::kGravity, "m/s^2", 1.0, "g [m/s\u00b2]"},
      {"kinetic_energy.png", "Kinetic energy", column::kKineticEnergy, "J/m", 1.0,
       "kinetic energy [J/m]"},
      {"unbalanced_force_ratio.png", "Unbalanced-force ratio (equilibrium measure)",
       column::kUnbalancedForceRatio, "-", 1.0, "R [-]", std::pair{1e-6, 1.0}},
  };
}

}  // namespace sphwall::render
