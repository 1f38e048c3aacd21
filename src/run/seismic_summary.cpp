#include "run/seismic_summary.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contract/summary_keys.hpp"
#include "model/effects/gravity.hpp"
#include "run/json_number.hpp"

namespace sphwall {

namespace k = contract::summary::seismic;


nlohmann::json carried_thrust_json(const CarriedThrustYield& y, std::optional<double> run) {
  nlohmann::json o = {{k::kCarriedHorizontal, y.horizontal},
                      {k::kCarriedVertical, y.vertical},
                      {k::kYieldCoefficient, finite_or_null(y.yield_coefficient)}};
  // k_y = 0: it slides before any shaking, and Newmark's block has no answer.
  const bool slides = y.yield_coefficient && *y.yield_coefficient > 0.0;
  o[k::kNewmark] = slides ? nlohmann::json(y.newmark.displacement) : nullptr;
  if (run) o[k::kRunOverNewmark] = run_over(o, *run);
  return o;
}

nlohmann::json run_over(const nlohmann::json& carried, double run) {
  const auto& newmark = carried[k::kNewmark];
  return newmark.is_number() && newmark.get<double>() > 0.0
             ? nlohmann::json(run / newmark.get<double>())
             : nlohmann::json(nullptr);
}

std::string compare_with_newmark(double run, double active_newmark,
                                 const nlohmann::json& under_run_thrust) {
  const auto& carried = under_run_thrust[k::kNewmark];
  if (!carried.is_number() || !(active_newmark > 0.0)) {
    return fmt::format("the run slid {:.3g} mm; no bracket: Newmark's block has no answer under "
                       "one of the two thrusts (k_y = 0 or none)",
                       1e3 * run);
  }
  const double low = std::min(active_newmark, carried.get<double>());
  const double high = std::max(active_newmark, carried.get<double>());
  return fmt::format(
      "the run slid {:.3g} mm, {} Newmark's {:.3g} mm under the active thrust and {:.3g} mm under "
      "the thrust its wall carried when the motion started",
      1e3 * run, run >= low && run <= high ? "between" : "outside", 1e3 * active_newmark,
      1e3 * carried.get<double>());
}

SeismicScene seismic_scene(const Scene& scene, const DesignChecks& checks,
                           const GroundMotion& motion) {
  const double g = gravity_schedule(scene).at(motion.start);
  SeismicScene out{seismic_checks(checks.ground, g, motion), {}};
  const SeismicChecks& c = out.checks;
  nlohmann::json j = {{k::kGravity, g},
                      {k::kHorizontalCoefficient, c.horizontal_coefficient},
                      {k::kVerticalCoefficient, c.vertical_coefficient},
                      {k::kPeakAcceleration, c.peak_acceleration},
                      {k::kPeakVelocity, c.peak_velocity},
                      {k::kThrustCoefficient, c.thrust_coefficient},
                      {k::kMononobeOkabe, finite_or_null(c.mononobe_okabe)},
                      {k::kThrustHorizontal, c.thrust.thrust.horizontal},
                      {k::kThrustHeight, c.thrust.application_height},
                      {k::kSlidingFactor, finite_or_null(c.wall.sliding)},
                      {k::kOverturningFactor, finite_or_null(c.wall.overturning)},
                      {k::kYieldCoefficient, finite_or_null(c.yield_coefficient)},
                      {k::kNewmark, c.newmark.displacement},
                      {k::kRichardsElms, c.richards_elms},
                      {k::kShakingStart, motion.start},
                      {k::kShakingEnd, motion.end()}};
  // The checks' at-rest thrust at that g (eq. 28b.1).
  const ThrustOnWall at_rest = checks_at(checks.ground, g).at_rest_thrust;
  j[k::kUnderAtRestThrust] = carried_thrust_json(
      carried_thrust_yield(checks.ground, g, motion, at_rest.thrust.horizontal,
                           at_rest.thrust.vertical),
      std::nullopt);
  nlohmann::json times = nlohmann::json::array(), displacements = nlohmann::json::array();
  const std::size_t every = std::max<std::size_t>(1, (c.times.size() + 399) / 400);
  for (std::size_t n = 0; n < c.newmark.history.size() && n < c.times.size(); n += every) {
    times.push_back(c.times[n]);
    displacements.push_back(c.newmark.history[n]);
  }
  j[k::kNewmarkHistory] = {{k::kHistoryTime, times}, {k::kHistoryDisplacement, displacements}};
  out.json = std::move(j);
  return out;
}

}  // namespace sphwall
