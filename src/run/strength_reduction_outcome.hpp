// Whether a strength-reduction trial failed (docs/method.md §24), from its series and the
// scene's [fos] table: pure functions of the columns. The trial fails when, after the
// reduction is complete (t_r + t_ramp), any of these holds; the first of them in this order
// decides it:
//   monitor growth  the monitored particle moved more than growth_limit over the final window
//                   (its displacement has not come to rest: the model does not converge);
//   monitor displacement  it moved more than displacement_limit (when > 0) since t_r, even if
//                   it came to rest again: a slide that stopped;
//   wall sliding    the first wall slid more than wall_sliding_limit × H since t_r;
//   wall tilting    it tilted more than wall_tilt_limit since t_r.
// A run stopped by a numerical failure failed too (decided by numerical_failure).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.hpp"
#include "model/effects/strength_reduction.hpp"

namespace sphwall {

// The trial as its effect holds it (model/effects/strength_reduction.hpp), with what the
// verdict needs besides: the reduced soils' names, where the followed particles started and the
// wall's height.
struct ReductionCriteria {
  StrengthReductionSpec spec;            // its materials are not read here: see `materials`
  StrengthReductionCriterion criterion;
  std::vector<std::string> materials;
  std::vector<Vec2> monitor_starts;      // the followed particles at t = 0
  double wall_height = 0.0;              // m, 0 without a wall
};

// The displacement's growth over the last `window` seconds: its last value minus its value at
// the last sample no later than t_end − window (its first sample if none is).
double growth_over_final_window(std::span<const double> time, std::span<const double> value,
                                double window);

// |Δ value| from the last sample at or before `from` (the first sample if none is) to the last.
double change_since(std::span<const double> time, std::span<const double> value, double from);

// The summary object contract::summary::kStrengthReduction. `wall_dx` and `wall_tilt` empty
// without a wall; `numerical_failure`: the run stopped before its end.
nlohmann::json strength_reduction_outcome(const ReductionCriteria& criteria,
                                          std::span<const double> time,
                                          std::span<const double> monitor_displacement,
                                          std::span<const double> wall_dx,
                                          std::span<const double> wall_tilt,
                                          bool numerical_failure);

}  // namespace sphwall
