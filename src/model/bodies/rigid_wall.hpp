// The rigid retaining wall (docs/method.md §11–13, paper eq. 30): a trapezoid of concrete
// standing on the ground, loaded by the soil (wall_soil_interaction), its own weight under g(t)
// and its contact with the fixed boundaries over its whole outline (bodies/outline_contact),
// integrated with the soil's kick–drift–kick. Its band of dummy particles moves with it and
// carries the soil's pressure.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "contract/run_folder.hpp"
#include "model/bodies/energy_balance.hpp"
#include "model/bodies/outline_contact.hpp"
#include "model/bodies/prescribed_motion.hpp"
#include "model/bodies/rigid_body.hpp"
#include "model/bodies/wall_geometry.hpp"
#include "model/bodies/wall_soil_interaction.hpp"
#include "model/effect.hpp"
#include "model/effects/gravity.hpp"
#include "model/effects/ground_motion.hpp"
#include "model/effects/local_damping_rule.hpp"
#include "model/scene.hpp"

namespace sphwall {

struct WallSnapshot {
  Vec2 displacement;  // of the centre of mass, m
  double tilt_deg;    // positive when the wall leans forward, away from the soil
  Vec2 velocity;
  double angular_velocity;
  Vec2 thrust;           // the retained soil's resultant load on the wall (not its base's), N/m
  double thrust_height;  // point of action of its horizontal part above the base, m
  double base_normal;    // Σ f_n of the contact with the fixed boundaries and a foundation, N/m
  double base_friction;  // Σ f_t, N/m (the x component on a level base)
  double gravity;        // m/s²
  double lowest_y;       // height of the lowest vertex, m
  contract::WallContactState contact_state;
};

class RigidWall final : public Effect,
                        public WritesSeries,
                        public ChecksHealth,
                        public CarriesState {
 public:
  // Wall dummies are particles [first_dummy, end_dummy) of `particles`; `index` is the
  // wall's place among the scene's walls (its series columns, contract::wall_columns).
  // `boundaries`: the fixed boundaries it can touch, `reach` how deep behind one a vertex
  // still touches it; `contact_period`: the period of its contact springs (outline_contact).
  RigidWall(const WallSpec& spec, const ParticleSet& particles, std::size_t first_dummy,
            std::size_t end_dummy, std::optional<GravitySchedule> gravity,
            std::vector<FixedPolyline> boundaries, double reach, double dx, double contact_period,
            std::size_t index);

  std::string_view name() const override { return "rigid_wall"; }
  Capabilities capabilities() const override {
    return {.phases = {Phase::Kick, Phase::Drift, Phase::Forces}, .reads_dummy_pair_forces = true};
  }
  void kick(StepContext& ctx, double half_dt) override;
  void drift(StepContext& ctx, double dt) override;
  void forces(StepContext& ctx) override;
  // The run in the frame of a shaken ground (docs/method.md §28a): the wall takes −M a_g(t).
  void shake_with(GroundMotion motion) { shaking_ = std::move(motion); }
  // A quasi-static stage (docs/method.md §15a): its force and torque damped by eq. 15a.1 on
  // each degree of freedom while the rule is active, once they are complete (the closing kick).
  void damp_locally(LocalDampingRule rule) { local_damping_ = rule; }
  // 20 steps a period of its contact springs (outline_contact.hpp): a bound only without soil,
  // whose step is otherwise 40 steps a period (docs/method.md §17). With mass scaling the
  // period is √β times longer (eq. 15a.4).
  double max_time_step(const StepContext& ctx) const override {
    return contact_period_ * std::sqrt(local_damping_.inertia_at(ctx.time)) / 20.0;
  }
  std::vector<SeriesColumn> series_columns() const override;
  void append_series(std::vector<double>& row) const override;
  // Penetration: a soil particle inside the wall, or a vertex of the wall inside a fixed
  // boundary, deeper than the bound; energy the wall gained that no load gave it.
  std::optional<HealthViolation> check_health(const StepContext& ctx,
                                              const HealthLimits& limits) const override;
  // Body, contact springs, gauge zero, energy account and last loads (what the next step
  // starts from).
  void save_state(EffectState& out) const override;
  void restore_state(const EffectState& in) override;

  const RigidBody& body() const { return body_; }
  const WallShape& shape() const { return shape_; }
  const WallSpec& spec() const { return spec_; }
  std::size_t index() const { return index_; }
  WallSnapshot snapshot() const;
  std::vector<Vec2> outline() const;  // world polygon now
  // The largest distance from the centre of mass to a vertex, m: every point of the body moves
  // at most |v| + |ω| reach() (v_p = v + ω × r).
  double reach() const;
  // The last contact with the fixed boundaries: its force on the wall (they take −it).
  const OutlineContactResult& contact() const { return contact_result_; }
  // The force the fixed boundaries exert on the wall: the contact's, or while the wall is
  // held, the reaction that holds it.
  Vec2 force_from_fixed_boundaries() const {
    return body_.motion == WallMotion::Fixed ? held_reaction_ : contact_result_.force;
  }
  double contact_period() const { return contact_period_; }

 private:
  void place_dummies(ParticleSet& p) const;
  std::optional<HealthViolation> check_body(const StepContext& ctx,
                                            const HealthLimits& limits) const;

  WallSpec spec_;
  std::size_t index_;
  WallShape shape_;
  PolygonMass mass_;  // per unit density
  RigidBody body_;
  std::vector<Vec2> body_polygon_;  // relative to the centre of mass
  Vec2 initial_position_;           // reference of the reported displacement (reset at zero_time)
  double initial_angle_ = 0.0;
  bool zeroed_ = false;
  bool released_ = false;  // has taken its initial velocity
  double contact_period_;
  OutlineContact contact_;
  WallSoilInteraction soil_;
  std::optional<GravitySchedule> gravity_;
  std::optional<GroundMotion> shaking_;  // the ground's a_g(t) of [shaking], if any
  LocalDampingRule local_damping_;       // none unless a quasi-static stage asks
  PrescribedMotion prescribed_;          // used when spec_.motion is "prescribed"
  std::size_t first_, end_;
  std::vector<Vec2> dummy_body_position_, dummy_body_normal_;
  std::vector<Mat2> dummy_body_reflection_;
  WallLoad load_;
  OutlineContactResult contact_result_;
  Vec2 held_reaction_ = Vec2::Zero();  // what the base supplies while the wall is held
  EnergyBalance energy_;
  Vec2 drift_velocity_ = Vec2::Zero();  // V^{n+½}, Ω^{n+½} and Δt of the last drift
  double drift_angular_velocity_ = 0.0, drift_dt_ = 0.0;
  bool closing_kick_ = false;  // the next kick closes a step (its forces are complete)
  double time_ = 0.0;
};

}  // namespace sphwall
