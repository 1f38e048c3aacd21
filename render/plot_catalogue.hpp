// The time-series plots a run gets in OUT/plots/: which series.csv column, in which unit.
#pragma once

#include <string>
#include <vector>

namespace sphwall::render {

struct PlotSpec {
  std::string file;  // in OUT/plots/
  std::string title;
  std::string column;       // series.csv column name
  std::string column_unit;  // its unit as the header gives it
  double factor = 1.0;      // column unit → plotted unit
  std::string axis_title;   // of the vertical axis, with the plotted unit
};

// Wall displacement, tilt and thrust (present only for runs with a wall), gravity and kinetic
// energy, each against time.
std::vector<PlotSpec> plot_catalogue();

}  // namespace sphwall::render
