#include "model/effects/local_damping.hpp"

#include <algorithm>
#include <cmath>

#include "contract/series_columns.hpp"
#include "core/parallel.hpp"
#include "model/component.hpp"

namespace sphwall {

namespace {

// Fixed blocks for the ratio's sums: each block sums in particle order and the blocks are
// added in block order, so R does not depend on the thread count.
constexpr std::size_t kSumBlock = 4096;

}  // namespace

// A step is held when its time is the last step's (TimeLoop::step, eq. 15a.3).
void LocalDamping::record_hold(const StepContext& ctx) {
  const bool held = ctx.time == holds_.clock && ctx.dt > 0.0;
  if (held) {
    holds_.held_time += ctx.dt;
    holds_.current += ctx.dt;
    ++holds_.held_steps;
  } else {
    if (holds_.current >= hold_limit_) {
      ++holds_.let_go;
      holds_.released = true;
    }
    holds_.current = 0.0;
  }
  holds_.clock = ctx.time;
}

bool LocalDamping::holds_time() const {
  return advance_ == LoadAdvance::Equilibrium && rule_.active(holds_.clock) &&
         !target_.met_by(last_) && holds_.current < hold_limit_ && !holds_.released;
}

void LocalDamping::save_state(EffectState& out) const {
  out.arrays["holds"] = {holds_.held_time, static_cast<double>(holds_.held_steps),
                         static_cast<double>(holds_.let_go), holds_.current, holds_.clock,
                         holds_.released ? 1.0 : 0.0, last_.ratio, last_.ratio_max,
                         last_.wall_speed};
}

void LocalDamping::restore_state(const EffectState& in) {
  const auto& h = in.get("holds", 9);
  holds_ = {h[0], static_cast<std::size_t>(h[1]), static_cast<std::size_t>(h[2]), h[3], h[4],
            h[5] != 0.0};
  last_ = {h[6], h[7], h[8]};
}

void LocalDamping::forces(StepContext& ctx) {
  record_hold(ctx);
  ParticleSet& p = ctx.particles;
  const std::size_t n = p.soil_count();
  const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
  block_force_.assign(blocks, 0.0);
  block_weight_.assign(blocks, 0.0);
  block_max_.assign(blocks, 0.0);
  const double g = gravity_ ? gravity_->at(ctx.time) : 0.0;
  const bool damp = rule_.active(ctx.time);
  const double inverse_inertia = 1.0 / rule_.inertia_at(ctx.time);  // eq. 15a.4
  for_each_block(n, kSumBlock, [&](std::size_t begin, std::size_t end) {
    double force = 0.0, weight = 0.0, largest = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      Vec2& a = p.acceleration[i];
      const double magnitude = a.norm();
      force += p.mass[i] * magnitude;
      weight += p.mass[i];
      largest = std::max(largest, magnitude);
      if (damp) {
        // eq. 15a.1 per component, v at the step's middle (the leapfrog's v^{n+½})
        a.x() = rule_.damped(a.x(), p.velocity[i].x());
        a.y() = rule_.damped(a.y(), p.velocity[i].y());
        if (inverse_inertia != 1.0) a *= inverse_inertia;
      }
    }
    const std::size_t b = begin / kSumBlock;
    block_force_[b] = force;
    block_weight_[b] = weight * g;
    block_max_[b] = largest;
  });
  double force = 0.0, weight = 0.0, largest = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    force += block_force_[b];
    weight += block_weight_[b];
    largest = std::max(largest, block_max_[b]);
  }
  double wall_speed = 0.0;
  for (const RigidWall* w : walls_) {
    // Held or moved by the user: what holds or moves it takes any imbalance.
    const RigidBody& body = w->body();
    if (body.motion != WallMotion::Free) continue;
    force += std::hypot(body.force.x(), body.force.y());
    weight += body.mass * g;
    // eq. 15a.5: |v_p| ≤ |v| + |ω| r_max for every point p of the body
    wall_speed =
        std::max(wall_speed, body.velocity.norm() + std::abs(body.angular_velocity) * w->reach());
  }
  last_.wall_speed = wall_speed;
  // eq. 15a.2; without gravity there is no applied force to measure against.
  last_.ratio = weight > 0.0 ? force / weight : std::nan("");
  last_.ratio_max = g > 0.0 ? largest / g : std::nan("");
  // Let go (eq. 15a.3), the load follows the schedule until the state is balanced again.
  if (holds_.released && target_.met_by(last_)) holds_.released = false;
}

std::vector<SeriesColumn> LocalDamping::series_columns() const {
  std::vector<SeriesColumn> columns = {{contract::column::kUnbalancedForceRatio, "-"},
                                       {contract::column::kUnbalancedForceRatioMax, "-"}};
  if (advance_ == LoadAdvance::Equilibrium) columns.push_back({contract::column::kHeldTime, "s"});
  return columns;
}

void LocalDamping::append_series(std::vector<double>& row) const {
  row.push_back(last_.ratio);
  row.push_back(last_.ratio_max);
  if (advance_ == LoadAdvance::Equilibrium) row.push_back(holds_.held_time);
}

namespace {

void declare(Declarations& d) {
  d.real("factor", "-", "0.8", {0.0, 1.0, false, true},
         "α of Cundall's local damping F_d = −α|F| sign(v) (Itasca's default 0.8)");
  d.real("from", "s", "0.0", {0.0}, "the quasi-static stage begins at this time");
  d.real("until", "s", "0.0", {0.0},
         "the stage ends at this time (0: no quasi-static stage, nothing is built)");
  d.real("ratio_target", "-", "1.0e-3", {0.0, 1.0, true},
         "the unbalanced-force ratio R a stage's end is held to (reported; with advance = "
         "\"equilibrium\" every step's, eq. 15a.3)");
  d.real("wall_speed_target", "m/s", "0.0", {0.0},
         "with advance = \"equilibrium\": the load is also held while a free wall's fastest "
         "point moves faster than this (|v| + |ω| r_max, eq. 15a.5), since a wall sliding "
         "steadily at its friction limit leaves R near 0 (0: R alone)");
  d.add("advance", ParamType::Choice, "-", "\"schedule\"",
        "how the stage's load advances: schedule (with the run's time) or equilibrium (the time, "
        "and every schedule of load with it, held while R > ratio_target; eq. 15a.3)")
      .choices = {"schedule", "equilibrium"};
  d.real("mass_scale", "-", "1.0", {1.0, 1e6},
         "β of mass scaling in the stage: the soil's and free walls' inertia β × their mass, "
         "never their weight; the step grows by √β (eq. 15a.4; 1: none)");
  d.real("hold_limit", "s", "1.0", {0.0, 1e6, true},
         "with advance = \"equilibrium\": a hold that lasts this long in step time is let go "
         "(and counted in summary.json's stages)");
}

std::optional<std::string> implied(const Scene& scene) {
  const Section s = scene.section("local_damping");
  if (!(s.real("until") > s.real("from"))) return std::nullopt;
  return "implied by [local_damping]";
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Section s = ctx.scene.section("local_damping");
  const LocalDampingRule rule{s.real("factor"), s.real("from"), s.real("until"),
                              s.real("mass_scale")};
  std::optional<GravitySchedule> gravity;
  if (const auto* g = ctx.find<Gravity>()) gravity = g->schedule();
  // The walls are damped by the same rule, on their own degrees of freedom, in their closing
  // kick (rigid_wall.hpp): the stage is solved for soil and wall together.
  std::vector<const RigidWall*> walls;
  for (const auto& a : ctx.built) {
    if (auto* wall = dynamic_cast<RigidWall*>(a.effect.get())) {
      wall->damp_locally(rule);
      walls.push_back(wall);
    }
  }
  const LoadAdvance advance =
      s.text("advance") == "equilibrium" ? LoadAdvance::Equilibrium : LoadAdvance::Schedule;
  const EquilibriumTarget target{.ratio = s.real("ratio_target"),
                                 .wall_speed = s.real("wall_speed_target")};
  return one_effect(std::make_unique<LocalDamping>(rule, target, advance, s.real("hold_limit"),
                                                   gravity, std::move(walls)),
                    reason);
}

}  // namespace

EffectComponent local_damping_component() {
  return {.name = "local_damping",
          .meaning = "a quasi-static stage: Cundall's local damping of soil and walls and the "
                     "unbalanced-force ratio (docs/method.md §15a)",
          .listable = false,
          .placement = Placement::Last,
          .table = "local_damping",
          .declare = declare,
          .implied = implied,
          .build = build};
}

}  // namespace sphwall
