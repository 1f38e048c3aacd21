// A quasi-static stage (docs/method.md §15a): Cundall's local damping of the soil and of every
// rigid wall while from ≤ t < until, and the equilibrium measure of the stage, the unbalanced-
// force ratio, every step (eq. 15a.2):
//   R = (Σ_i m_i |a_i| + Σ_w |F_w|) / (Σ_i m_i g(t) + Σ_w M_w g(t)),
//   R_max = max_i |a_i| / g(t),
// a_i the soil particle's acceleration from every force before the damping, F_w a wall's
// resultant (its weight, the soil's load and its base contact). It runs after every other
// force (placement Last), so what it damps is the whole unbalanced force.
#pragma once

#include <optional>
#include <vector>

#include "model/bodies/rigid_wall.hpp"
#include "model/effect.hpp"
#include "model/effects/gravity.hpp"
#include "model/effects/local_damping_rule.hpp"

namespace sphwall {

struct UnbalancedForce {
  double ratio = 0.0;      // R, eq. 15a.2
  double ratio_max = 0.0;  // R_max
};

class LocalDamping final : public Effect, public WritesSeries {
 public:
  LocalDamping(LocalDampingRule rule, double ratio_target, std::optional<GravitySchedule> gravity,
               std::vector<const RigidWall*> walls)
      : rule_(rule), ratio_target_(ratio_target), gravity_(std::move(gravity)),
        walls_(std::move(walls)) {}
  std::string_view name() const override { return "local_damping"; }
  Capabilities capabilities() const override { return {.phases = {Phase::Forces}}; }
  void forces(StepContext& ctx) override;
  std::vector<SeriesColumn> series_columns() const override;
  void append_series(std::vector<double>& row) const override;

  const LocalDampingRule& rule() const { return rule_; }
  double ratio_target() const { return ratio_target_; }
  const UnbalancedForce& last() const { return last_; }

 private:
  LocalDampingRule rule_;
  double ratio_target_;
  std::optional<GravitySchedule> gravity_;
  std::vector<const RigidWall*> walls_;
  UnbalancedForce last_;
  std::vector<double> block_force_, block_weight_, block_max_;
};

}  // namespace sphwall
