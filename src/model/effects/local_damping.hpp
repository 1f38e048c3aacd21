// A quasi-static stage (docs/method.md §15a): Cundall's local damping of the soil and of every
// rigid wall while from ≤ t < until, and the equilibrium measure of the stage, the unbalanced-
// force ratio, every step (eq. 15a.2):
//   R = (Σ_i m_i |a_i| + Σ_w |F_w|) / (Σ_i m_i g(t) + Σ_w M_w g(t)),
//   R_max = max_i |a_i| / g(t),
// a_i the soil particle's acceleration from every force before the damping, F_w a wall's
// resultant (its weight, the soil's load and its base contact). It runs after every other
// force (placement Last), so what it damps is the whole unbalanced force.
// Advanced in equilibrium (advance = "equilibrium", eq. 15a.3), it holds the run's clock, and
// with it every schedule of load, for each step after one whose R exceeds the target, so that
// the load rises only through states within the target of equilibrium. With a wall speed
// target v_w > 0 it also holds while a free wall's fastest point moves faster than v_w
// (|v| + |ω| r_max, eq. 15a.5): a wall sliding steadily at its base's friction limit is balanced
// (R ≈ 0) and local damping, which takes a share of the force, never stops it. A hold that lasts
// `hold_limit` of step time is let go, and counted, and the load then follows the schedule
// until R is back within the target.
// With mass scaling (mass_scale = β > 1, eq. 15a.4) the inertia of the soil and of every free
// wall is β times its mass in the stage, never its weight: each acceleration, once damped, is
// divided by β, and the stable step grows by √β. An equilibrium does not depend on β; only
// how the load's rise is followed does.
#pragma once

#include <optional>
#include <vector>

#include "model/bodies/rigid_wall.hpp"
#include "model/effect.hpp"
#include "model/effects/gravity.hpp"
#include "model/effects/local_damping_rule.hpp"

namespace sphwall {

// How a quasi-static stage's load advances (docs/method.md §15a).
enum class LoadAdvance {
  Schedule,     // with the run's time, at the schedule's rate
  Equilibrium,  // the time held while R > ratio_target (eq. 15a.3)
};

// What the holds of a stage advanced in equilibrium took.
struct HoldRecord {
  double held_time = 0.0;        // Σ Δt of the held steps, s
  std::size_t held_steps = 0;
  std::size_t let_go = 0;        // holds that reached hold_limit and were let go
  double current = 0.0;          // Σ Δt of the hold going on, s
  double clock = -1.0;           // the run's time of the last step seen
  bool released = false;         // let go, and not yet back within the target since
};

struct UnbalancedForce {
  double ratio = 0.0;       // R, eq. 15a.2
  double ratio_max = 0.0;   // R_max
  double wall_speed = 0.0;  // the fastest free wall's |v| + |ω| r_max, m/s (eq. 15a.5)
};

// The criterion of a stage advanced in equilibrium (eq. 15a.3, 15a.5).
struct EquilibriumTarget {
  double ratio = 1e-3;       // R at most
  double wall_speed = 0.0;   // m/s at most; 0: R alone
  bool met_by(const UnbalancedForce& state) const {
    return !(state.ratio > ratio) && !(wall_speed > 0.0 && state.wall_speed > wall_speed);
  }
};

class LocalDamping final : public Effect,
                           public WritesSeries,
                           public HoldsTime,
                           public ScalesInertia,
                           public CarriesState {
 public:
  LocalDamping(LocalDampingRule rule, EquilibriumTarget target, LoadAdvance advance,
               double hold_limit, std::optional<GravitySchedule> gravity,
               std::vector<const RigidWall*> walls)
      : rule_(rule), target_(target), advance_(advance), hold_limit_(hold_limit),
        gravity_(std::move(gravity)), walls_(std::move(walls)) {}
  std::string_view name() const override { return "local_damping"; }
  Capabilities capabilities() const override { return {.phases = {Phase::Forces}}; }
  void forces(StepContext& ctx) override;
  std::vector<SeriesColumn> series_columns() const override;
  void append_series(std::vector<double>& row) const override;
  // eq. 15a.3: hold the clock while the stage is on and the last step's R exceeds the target.
  bool holds_time() const override;
  double soil_inertia(double time) const override { return rule_.inertia_at(time); }
  void save_state(EffectState& out) const override;
  void restore_state(const EffectState& in) override;

  const LocalDampingRule& rule() const { return rule_; }
  double ratio_target() const { return target_.ratio; }
  double wall_speed_target() const { return target_.wall_speed; }
  LoadAdvance advance() const { return advance_; }
  double hold_limit() const { return hold_limit_; }
  const HoldRecord& holds() const { return holds_; }
  const UnbalancedForce& last() const { return last_; }

 private:
  void record_hold(const StepContext& ctx);

  LocalDampingRule rule_;
  EquilibriumTarget target_;
  LoadAdvance advance_;
  double hold_limit_;
  HoldRecord holds_;
  std::optional<GravitySchedule> gravity_;
  std::vector<const RigidWall*> walls_;
  UnbalancedForce last_;
  std::vector<double> block_force_, block_weight_, block_max_;
};

}  // namespace sphwall
