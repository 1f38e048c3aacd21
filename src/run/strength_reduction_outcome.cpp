#include "run/strength_reduction_outcome.hpp"

#include <fmt/format.h>

#include <cmath>

#include "contract/run_folder.hpp"

namespace sphwall {

namespace {

// The last sample index at or before `t` (0 when every sample is later).
std::size_t last_at_or_before(std::span<const double> time, double t) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] <= t) k = i;
  }
  return k;
}

nlohmann::json points(const std::vector<Vec2>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& p : list) out.push_back({p.x(), p.y()});
  return out;
}

}  // namespace

double growth_over_final_window(std::span<const double> time, std::span<const double> value,
                                double window) {
  if (time.empty() || value.size() != time.size()) return 0.0;
  return value.back() - value[last_at_or_before(time, time.back() - window)];
}

double change_since(std::span<const double> time, std::span<const double> value, double from) {
  if (time.empty() || value.size() != time.size()) return 0.0;
  return std::abs(value.back() - value[last_at_or_before(time, from)]);
}

nlohmann::json strength_reduction_outcome(const ReductionCriteria& trial, std::span<const double> time,
                                          std::span<const double> monitor_displacement,
                                          std::span<const double> wall_dx,
                                          std::span<const double> wall_tilt,
                                          bool numerical_failure) {
  namespace r = contract::summary::reduction;
  namespace decided = r::decided;
  const StrengthReductionSpec& spec = trial.spec;
  const StrengthReductionCriterion& c = trial.criterion;
  nlohmann::json out = {{r::kFactor, spec.factor},
                        {r::kMaterials, trial.materials},
                        {r::kReduceTime, spec.reduce_time},
                        {r::kRampTime, spec.ramp_time},
                        {r::kWindow, c.window},
                        {r::kGrowthLimit, c.growth_limit},
                        {r::kDisplacementLimit, c.displacement_limit},
                        {r::kMonitorPoint, points(c.monitor_points)},
                        {r::kMonitorStart, points(trial.monitor_starts)}};
  const double displacement = monitor_displacement.empty() ? 0.0 : monitor_displacement.back();
  const double growth = growth_over_final_window(time, monitor_displacement, c.window);
  out[r::kMonitorDisplacement] = displacement;
  out[r::kMonitorGrowth] = growth;
  const double t_end = time.empty() ? 0.0 : time.back();

  std::string decided_by = decided::kAtRest, decision;
  if (numerical_failure) {
    decided_by = decided::kNumericalFailure;
    decision = fmt::format("the run stopped by a numerical failure at t = {:.4g} s", t_end);
  } else if (growth > c.growth_limit) {
    decided_by = decided::kMonitorGrowth;
    decision = fmt::format(
        "a monitored particle moved {:.4g} m over the last {:g} s (limit {:g} m): it does not "
        "come to rest",
        growth, c.window, c.growth_limit);
  } else if (c.displacement_limit > 0.0 && displacement > c.displacement_limit) {
    decided_by = decided::kMonitorDisplacement;
    decision = fmt::format(
        "a monitored particle moved {:.4g} m since t = {:g} s (limit {:g} m): the soil slid, "
        "though it moved only {:.4g} m over the last {:g} s",
        displacement, spec.reduce_time, c.displacement_limit, growth, c.window);
  }
  if (trial.wall_height > 0.0 && !wall_dx.empty()) {
    const double slid = change_since(time, wall_dx, spec.reduce_time);
    const double tilted = change_since(time, wall_tilt, spec.reduce_time);
    const double slide_limit = c.wall_sliding_limit * trial.wall_height;
    out[r::kWallDisplacement] = slid;
    out[r::kWallTilt] = tilted;
    out[r::kWallSlidingLimit] = slide_limit;
    out[r::kWallTiltLimit] = c.wall_tilt_limit;
    if (decision.empty() && slid > slide_limit) {
      decided_by = decided::kWallSliding;
      decision = fmt::format("the wall slid {:.4g} m after t = {:g} s (limit {:.4g} m = {:g} H)",
                             slid, spec.reduce_time, slide_limit, c.wall_sliding_limit);
    } else if (decision.empty() && tilted > c.wall_tilt_limit) {
      decided_by = decided::kWallTilting;
      decision = fmt::format("the wall tilted {:.4g}° after t = {:g} s (limit {:g}°)", tilted,
                             spec.reduce_time, c.wall_tilt_limit);
    }
  }
  if (decision.empty()) {
    decision = fmt::format(
        "at rest: the monitored particles moved at most {:.4g} m over the last {:g} s (limit "
        "{:g} m){}",
        growth, c.window, c.growth_limit,
        trial.wall_height > 0.0 ? " and the wall stayed within its limits" : "");
  }
  out[r::kFailed] = decided_by != decided::kAtRest;
  out[r::kDecidedBy] = decided_by;
  out[r::kDecision] = decision;
  return out;
}

}  // namespace sphwall
