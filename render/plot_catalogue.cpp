#include "render/plot_catalogue.hpp"

namespace sphwall::render {

std::vector<PlotSpec> plot_catalogue() {
  return {
      {"wall_displacement.png", "Wall horizontal displacement", "wall_dx", "m", 1e3,
       "displacement u_x [mm]"},
      {"wall_tilt.png", "Wall tilt (+ leaning forward)", "wall_tilt", "deg", 1.0, "tilt [deg]"},
      {"wall_thrust.png", "Horizontal soil thrust on the wall", "thrust_x", "N/m", 1e-3,
       "thrust T_x [kN/m]"},
      {"gravity.png", "Gravity", "gravity", "m/s^2", 1.0, "g [m/s\u00b2]"},
      {"kinetic_energy.png", "Kinetic energy", "kinetic_energy", "J/m", 1.0,
       "kinetic energy [J/m]"},
  };
}

}  // namespace sphwall::render
