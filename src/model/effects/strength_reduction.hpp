// Strength reduction for a factor-of-safety trial (docs/method.md §24): the scene's [fos] table.
// Until `reduce_time` the soil has its full strength (or, for F < 1, the trial's greater one
// from the start); from then on every reduced material's cohesion and tan φ are divided by
// F(t), which goes linearly from F_0 = min(1, F) to the trial's factor F over `ramp_time`
// (at once when 0):
//   F(t) = F_0 for t < t_r,   F(t) = F_0 + (F − F_0) min(1, (t − t_r) / t_ramp) after.
// It follows the soil particles that start nearest to the monitoring points (the crest, the
// wall's top) and records the largest distance one of them has moved from where it stood at
// t_r (series monitor_displacement), from which run/strength_reduction_outcome judges whether
// the trial failed.
#pragma once

#include <vector>

#include "model/effect.hpp"
#include "model/scene.hpp"

namespace sphwall {

struct StrengthReductionSpec {
  double factor = 1.0;       // F
  double reduce_time = 0.0;  // t_r, s
  double ramp_time = 0.0;    // t_ramp, s
  std::vector<int> materials;  // indices into Scene::materials of the reduced soils
};

// The failure criterion the [fos] table declares, judged by run/strength_reduction_outcome.
struct StrengthReductionCriterion {
  std::vector<Vec2> monitor_points;  // as declared
  double window = 0.5;               // s
  double growth_limit = 0.01;        // m
  double displacement_limit = 0.0;   // m since t_r; 0: none
  double wall_sliding_limit = 0.01;  // × H
  double wall_tilt_limit = 1.0;      // deg
};

// F(t) of the header's formula.
double reduction_factor_at(const StrengthReductionSpec& spec, double time);

// Whether the scene is a strength-reduction trial: its [fos] table names a monitoring point.
bool is_strength_reduction_trial(const Scene& scene);

class StrengthReduction final : public Effect,
                                public AdjustsMaterials,
                                public WritesSeries,
                                public CarriesState {
 public:
  StrengthReduction(StrengthReductionSpec spec, StrengthReductionCriterion criterion,
                    std::vector<std::size_t> monitor_slots, std::vector<Vec2> monitor_starts);
  std::string_view name() const override { return "strength_reduction"; }
  Capabilities capabilities() const override { return {.phases = {Phase::Kick}}; }
  // Follows the monitored particles (after the drift and after the last kick of each step).
  void kick(StepContext& ctx, double half_dt) override;

  void adjust_materials(double time, std::vector<std::unique_ptr<Material>>& materials) override;

  std::vector<SeriesColumn> series_columns() const override;
  void append_series(std::vector<double>& row) const override;

  void save_state(EffectState& out) const override;
  void restore_state(const EffectState& in) override;
  void reorder_soil(const std::vector<int>& order) override;

  const StrengthReductionSpec& spec() const { return spec_; }
  const StrengthReductionCriterion& criterion() const { return criterion_; }
  const std::vector<Vec2>& monitor_starts() const { return monitor_starts_; }

 private:
  StrengthReductionSpec spec_;
  StrengthReductionCriterion criterion_;
  std::vector<std::size_t> monitor_slots_;
  std::vector<Vec2> monitor_starts_;  // where the monitored particles stand at t = 0
  bool captured_ = false;             // their positions at t_r are known
  std::vector<Vec2> at_reduction_;    // and are these
  double factor_now_ = 1.0;           // F(t) of the last adjustment
  double displacement_ = 0.0;         // max |x − x(t_r)|, 0 before t_r
};

}  // namespace sphwall
