#include "run/thrust_along_run.hpp"

#include <cmath>

#include "contract/run_folder.hpp"

namespace sphwall {

nlohmann::json thrust_along_run(const DesignChecks& checks, const TimeSeries& series,
                                int wall_index, double zero_time, double window) {
  namespace key = contract::summary::design;
  namespace tk = key::thrust_along_run;
  nlohmann::json out = nlohmann::json::array();
  const auto t = series.column(contract::column::kTime);
  const auto g = series.column(contract::column::kGravity);
  const auto thrust = series.column(contract::wall_columns(wall_index).thrust_x);
  if (t.empty() || g.size() != t.size() || thrust.size() != t.size()) return out;
  for (const ChecksAtGravity& level : checks.curve) {
    // The first row from the gauge zero at which g(t) has reached the level (to round-off).
    std::size_t first = t.size();
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] >= zero_time && g[k] >= level.gravity * (1.0 - 1e-9)) {
        first = k;
        break;
      }
    }
    if (first == t.size()) continue;
    double sum = 0.0;
    int rows = 0;
    for (std::size_t k = first; k < t.size() && t[k] <= t[first] + window; ++k) {
      sum += thrust[k];
      ++rows;
    }
    const double run = sum / rows;
    const double wedge = level.thrust.thrust.horizontal;
    const nlohmann::json ratio = wedge > 0.0 ? nlohmann::json(run / wedge) : nlohmann::json("inf");
    out.push_back({{key::kGravityOverG, level.gravity / checks.unit_gravity},
                   {tk::kTime, t[first]},
                   {tk::kRunThrust, run},
                   {tk::kWedgeThrust, wedge},
                   {tk::kRatio, ratio},
                   {tk::kWindow, window}});
  }
  return out;
}

}  // namespace sphwall
