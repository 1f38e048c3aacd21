#include "solver/time_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/parallel.hpp"

namespace sphwall {

namespace {

// Step 6 for one soil particle: ρ += Δt dρ/dt and σ ← the material's update from ε̇ and ω̇
// (docs/method.md §7, Jaumann rate).
class StressAndDensityUpdate final : public ParticleUpdate {
 public:
  StressAndDensityUpdate(ParticleSet& p, const std::vector<std::unique_ptr<Material>>& materials,
                         double dt)
      : p_(p), materials_(materials), dt_(dt) {}
  void one(std::size_t i) const {
    p_.density[i] += dt_ * p_.density_rate[i];
    p_.stress[i] = materials_[p_.material_id[i]]->update(p_.stress[i], p_.strain_rate[i],
                                                         p_.spin[i], dt_, p_.material_state[i]);
  }
  void operator()(std::size_t begin, std::size_t end) const override {
    for (std::size_t i = begin; i < end; ++i) one(i);
  }

 private:
  ParticleSet& p_;
  const std::vector<std::unique_ptr<Material>>& materials_;
  double dt_;
};

}  // namespace

TimeLoop::TimeLoop(ParticleSet& particles, std::vector<std::unique_ptr<Material>> materials,
                   std::vector<ActiveEffect> effects, std::unique_ptr<Kernel> kernel,
                   const Box& grid_box, double cfl, ScanLimits scan_limits, HealthChecks health,
                   double skin_over_h)
    : particles_(particles),
      materials_(std::move(materials)),
      effects_(std::move(effects)),
      kernel_(std::move(kernel)),
      search_(grid_box, kernel_->support_radius(),
              skin_over_h * kernel_->smoothing_length()),
      cfl_(cfl),
      scan_limits_(std::move(scan_limits)),
      health_(std::move(health)),
      stress_update_effect_(effects_.size()) {
  for (const auto& e : effects_) {
    capabilities_.push_back(e.effect->capabilities());
    predicts_velocity_ = predicts_velocity_ || capabilities_.back().reads_predicted_velocity;
    if (auto* a = dynamic_cast<AdjustsMaterials*>(e.effect.get())) material_adjusters_.push_back(a);
    if (auto* h = dynamic_cast<const HoldsTime*>(e.effect.get())) time_holders_.push_back(h);
    if (auto* s = dynamic_cast<const ScalesInertia*>(e.effect.get())) inertia_scalers_.push_back(s);
  }
  check_write_order();
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    if (capabilities_[k].uses(Phase::Rates)) stress_update_effect_ = k;
  }
  if (stress_update_effect_ < effects_.size() &&
      !capabilities_[stress_update_effect_].runs_stress_update) {
    stress_update_effect_ = effects_.size();
  }
  // The pipeline needs every Prepare and Rates effect to run in blocks, and the stress update
  // in the rates pass.
  pipeline_ = stress_update_effect_ < effects_.size();
  for (const auto& c : capabilities_) {
    const bool staged = c.uses(Phase::Prepare) || c.uses(Phase::Rates);
    if (staged && !c.runs_in_blocks) pipeline_ = false;
  }
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    const auto& e = effects_[k];
    timers_.push_back({std::string(e.effect->name()), e.reason});
    if (k == stress_update_effect_) timers_.back().name += "+stress_update";
    neighbours_.with_kernel_values =
        neighbours_.with_kernel_values || capabilities_[k].reads_kernel_values;
  }
  neighbour_timer_ = timers_.size();
  timers_.push_back({"neighbour_search", "core"});
  stress_timer_ = timers_.size();  // unused when a pass runs the stress update
  if (stress_update_effect_ == effects_.size()) timers_.push_back({"stress_update", "core"});
  integration_timer_ = timers_.size();
  timers_.push_back({"integration", "core"});
  health_timer_ = timers_.size();
  timers_.push_back({"health_checks", "core"});
}

// Nothing clears the rates and accelerations between steps, so in the Rates and Forces phases
// every effect that sets its field comes before every one that adds to a field.
void TimeLoop::check_write_order() const {
  for (const Phase phase : {Phase::Rates, Phase::Forces}) {
    bool setter = false, adder = false;
    for (std::size_t k = 0; k < effects_.size(); ++k) {
      if (!capabilities_[k].uses(phase)) continue;
      const bool sets = capabilities_[k].writes == Write::Sets;
      if ((sets && adder) || (!sets && !setter)) {
        throw std::logic_error(
            fmt::format("effect '{}' {} a field of its phase before any effect set it",
                        effects_[k].effect->name(), sets ? "sets" : "adds to"));
      }
      setter = setter || sets;
      adder = adder || !sets;
    }
  }
  // A body takes back what its dummies gave the soil: all of it, so after every pair term.
  bool reader = false;
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    if (!capabilities_[k].uses(Phase::Forces)) continue;
    if (capabilities_[k].writes_dummy_pair_forces && reader) {
      throw std::logic_error(fmt::format(
          "effect '{}' adds dummy pair forces after a body read them", effects_[k].effect->name()));
    }
    reader = reader || capabilities_[k].reads_dummy_pair_forces;
  }
}

StepContext TimeLoop::context(double dt) {
  StepContext ctx{particles_,           neighbours_, *kernel_, boundary_pair_velocity_,
                  boundary_pair_acceleration_, time_,      dt};
  ctx.stable_dt = dt > 0.0 ? std::max(dt, next_dt_) : dt;
  if (predicts_velocity_) {
    ctx.predicted_velocity = &predicted_velocity_;
    ctx.boundary_pair_predicted_velocity = &boundary_pair_predicted_velocity_;
  }
  return ctx;
}

// eq. 16.1: v^{n+1} ≈ v^{n+½} + ½Δt a^n, for the velocity-dependent forces at t^{n+1}; the
// acceleration is still the previous step's here (the Forces phase has not run).
void TimeLoop::predict_velocities(double dt) {
  if (!predicts_velocity_) return;
  ParticleSet& p = particles_;
  predicted_velocity_.resize(p.soil_count());
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    predicted_velocity_[i] = p.velocity[i] + 0.5 * dt * p.acceleration[i];
  });
}

void TimeLoop::size_boundary_pair_arrays() {
  boundary_pair_velocity_.resize(neighbours_.boundary.total(), Vec2::Zero());
  boundary_pair_acceleration_.resize(neighbours_.boundary.total(), Vec2::Zero());
  if (predicts_velocity_) {
    boundary_pair_predicted_velocity_.resize(neighbours_.boundary.total(), Vec2::Zero());
  }
}

void TimeLoop::run_phase(Phase phase, StepContext& ctx) {
  const ParticleUpdate* after_rates = ctx.after_rates;  // for stress_update_effect_ only
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    Effect& e = *effects_[k].effect;
    if (!capabilities_[k].uses(phase)) continue;
    ScopedTimer timer(timers_[k]);
    ctx.after_rates = k == stress_update_effect_ ? after_rates : nullptr;
    switch (phase) {
      case Phase::Kick:
        e.kick(ctx, 0.5 * ctx.dt);
        break;
      case Phase::Drift:
        e.drift(ctx, ctx.dt);
        break;
      case Phase::Prepare:
        e.prepare(ctx);
        break;
      case Phase::Rates:
        e.rates(ctx);
        break;
      case Phase::Forces:
        e.forces(ctx);
        break;
    }
  }
}

void TimeLoop::neighbour_search() {
  ScopedTimer timer(timers_[neighbour_timer_]);
  rebuild_if_needed();
  search_.refresh(particles_, *kernel_, neighbours_);
  size_boundary_pair_arrays();
}

void TimeLoop::rebuild_if_needed() {
  if (search_.needs_rebuild(particles_)) {
    const std::vector<int> order = search_.rebuild(particles_);
    for (auto& e : effects_) {
      if (e.state) e.state->reorder_soil(order);
    }
  }
}

// The rows are refreshed, the Prepare and Rates phases run, and the Forces effects prepare
// what they read of each particle's own updated state, block by block: each block's rows are
// read by its phases right after they were written, and its stress right after its update,
// from the cache. Every stage writes only its block's rows, rates, stress and the per-particle
// values of its own effect, so the blocks can go in any order and the results are those of
// the phases one after the other. Each thread clocks its stages; the wall time of the blocks
// is shared among the stages' timers as the threads' time was.
void TimeLoop::refresh_prepare_and_rates(StepContext& ctx, const ParticleUpdate& update) {
  using Clock = std::chrono::steady_clock;
  // Stage 0 refreshes the rows (the neighbour search's timer); then one stage an effect.
  enum class Work { RefreshRows, RunBlock, PrepareForces };
  struct Stage {
    std::size_t timer;
    Effect* effect;
    StepContext context;
    Work work;
  };
  std::vector<Stage> stages{{neighbour_timer_, nullptr, ctx, Work::RefreshRows}};
  for (const Phase phase : {Phase::Prepare, Phase::Rates, Phase::Forces}) {
    for (std::size_t k = 0; k < effects_.size(); ++k) {
      Effect& e = *effects_[k].effect;
      if (!capabilities_[k].uses(phase)) continue;
      const bool forces = phase == Phase::Forces;
      if (forces && !capabilities_[k].prepares_after_stress_update) continue;
      const auto start = Clock::now();
      if (forces) {
        e.begin_preparation_blocks(ctx);
      } else {
        e.begin_blocks(ctx);
      }
      timers_[k].seconds += std::chrono::duration<double>(Clock::now() - start).count();
      stages.push_back({k, &e, ctx, forces ? Work::PrepareForces : Work::RunBlock});
      stages.back().context.after_rates = k == stress_update_effect_ ? &update : nullptr;
    }
  }
  std::vector<double> thread_seconds(stages.size(), 0.0);
  const std::size_t n = particles_.soil_count();
  const long blocks = static_cast<long>((n + kPipelineBlock - 1) / kPipelineBlock);
  const auto start = Clock::now();
#pragma omp parallel
  {
    std::vector<double> mine(stages.size(), 0.0);
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b) {
      const std::size_t begin = static_cast<std::size_t>(b) * kPipelineBlock;
      const std::size_t end = std::min(n, begin + kPipelineBlock);
      auto t = Clock::now();
      for (std::size_t s = 0; s < stages.size(); ++s) {
        Stage& stage = stages[s];
        switch (stage.work) {
          case Work::RefreshRows:
            search_.refresh_block(particles_, *kernel_, neighbours_, begin, end);
            break;
          case Work::RunBlock:
            stage.effect->run_block(stage.context, begin, end);
            break;
          case Work::PrepareForces:
            stage.effect->prepare_block(stage.context, begin, end);
            break;
        }
        const auto now = Clock::now();
        mine[s] += std::chrono::duration<double>(now - t).count();
        t = now;
      }
    }
#pragma omp critical
    for (std::size_t s = 0; s < stages.size(); ++s) thread_seconds[s] += mine[s];
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  double threads_total = 0.0;
  for (double t : thread_seconds) threads_total += t;
  for (std::size_t s = 0; s < stages.size(); ++s) {
    PhaseTimer& timer = timers_[stages[s].timer];
    timer.seconds += threads_total > 0.0 ? wall * thread_seconds[s] / threads_total : 0.0;
    // The neighbour search counted its call already, and a Forces effect counts its own.
    if (stages[s].work == Work::RunBlock) ++timer.calls;
  }
}

// The soil's limits are +infinity without soil (no signal speed, no acceleration); an effect
// that gives no positive limit is a programming error, not a numerical failure of the run.
double TimeLoop::stable_step(const StepContext& ctx) const {
  double inertia = 1.0;  // eq. 15a.4
  for (const ScalesInertia* s : inertia_scalers_) inertia *= s->soil_inertia(ctx.time);
  double dt = stable_time_step(scan_, kernel_->smoothing_length(), cfl_, inertia);
  for (const auto& e : effects_) {
    const double limit = e.effect->max_time_step(ctx);
    if (!(limit > 0.0)) {
      throw std::logic_error(
          fmt::format("effect '{}' gave max_time_step = {:g} s at t = {:g} s; "
                      "it must be positive (+infinity for no limit)",
                      e.effect->name(), limit, ctx.time));
    }
    dt = std::min(dt, limit);
  }
  return dt;
}

void TimeLoop::initialise() {
  neighbour_search();
  predict_velocities(0.0);
  StepContext ctx = context(0.0);
  run_phase(Phase::Prepare, ctx);
  run_phase(Phase::Forces, ctx);
  ScopedTimer timer(timers_[integration_timer_]);
  scan_ = scan_particles(particles_, &scan_limits_);
  next_dt_ = stable_step(ctx);
  reference_dt_ = next_dt_;
}

void TimeLoop::resume(const State& state, const VerletNeighbourSearch::State& search) {
  time_ = state.time;
  steps_ = state.steps;
  last_dt_ = state.last_dt;
  reference_dt_ = state.reference_dt;
  search_.restore(search);
  neighbour_search();
  scan_ = scan_particles(particles_, &scan_limits_);
  // As the step that was checkpointed computed it after its last kick.
  next_dt_ = stable_step(context(last_dt_));
}

void TimeLoop::update_stress_and_density(double dt) {
  ScopedTimer timer(timers_[stress_timer_]);
  const StressAndDensityUpdate update(particles_, materials_, dt);
  for_each_particle(particles_.soil_count(), [&](std::size_t i) { update.one(i); });
}

void TimeLoop::step(double max_dt) {
  ParticleSet& p = particles_;
  if (!(max_dt > 0.0)) {
    throw std::logic_error(
        fmt::format("a step must be allowed a positive length; got max_dt = "
                    "{:g} s at t = {:g} s",
                    max_dt, time_));
  }
  // eq. 15a.3: a held step lands on no output time, since its time does not move.
  bool held = false;
  for (const HoldsTime* h : time_holders_) held = held || h->holds_time();
  const double dt = held ? next_dt_ : std::min(next_dt_, max_dt);
  if (!std::isfinite(dt)) {
    throw std::logic_error(
        fmt::format("no bound on the step at t = {:g} s: no soil, no effect "
                    "limits it (max_time_step) and max_dt is {:g} s",
                    time_, max_dt));
  }
  {
    ScopedTimer timer(timers_[integration_timer_]);
    // Nothing clears the rates and accelerations: the core pair passes set them (effect.hpp,
    // Phase), which saves a stream of writes over every soil particle.
    const double max_speed2 = max_over_particles(p.soil_count(), [&](std::size_t i) {
      p.velocity[i] += 0.5 * dt * p.acceleration[i];
      p.position[i] += dt * p.velocity[i];
      return p.velocity[i].squaredNorm();
    });
    search_.add_soil_travel(dt * std::sqrt(max_speed2));
  }
  {
    StepContext before = context(dt);
    run_phase(Phase::Kick, before);
    run_phase(Phase::Drift, before);
  }
  if (pipeline_) {
    ScopedTimer timer(timers_[neighbour_timer_]);
    rebuild_if_needed();
    search_.size_rows(particles_, neighbours_);  // the rows are refreshed in the pipeline
    size_boundary_pair_arrays();
  } else {
    neighbour_search();
  }
  {
    ScopedTimer timer(timers_[integration_timer_]);
    predict_velocities(dt);
  }
  if (!held) time_ += dt;
  last_held_ = held;
  for (AdjustsMaterials* a : material_adjusters_) a->adjust_materials(time_, materials_);
  StepContext ctx = context(dt);
  const StressAndDensityUpdate update(particles_, materials_, dt);
  if (pipeline_) {
    refresh_prepare_and_rates(ctx, update);
  } else {
    run_phase(Phase::Prepare, ctx);
    ctx.after_rates = &update;
    run_phase(Phase::Rates, ctx);
    ctx.after_rates = nullptr;
    if (stress_update_effect_ == effects_.size()) update_stress_and_density(dt);
  }
  run_phase(Phase::Forces, ctx);
  // The bodies' half kick reads only their own forces, so the soil's can follow it, in the
  // scan's pass.
  run_phase(Phase::Kick, ctx);
  {
    ScopedTimer timer(timers_[integration_timer_]);
    scan_ = kick_and_scan(p, 0.5 * dt, &scan_limits_);
    next_dt_ = stable_step(ctx);
  }
  ++steps_;
  last_dt_ = dt;
  ScopedTimer timer(timers_[health_timer_]);
  health_.after_step(scan_, ctx, effects_, steps_, next_dt_, reference_dt_);
}

std::size_t TimeLoop::memory_bytes() const {
  return particles_.memory_bytes() + neighbours_.memory_bytes() + search_.memory_bytes() +
         (boundary_pair_velocity_.capacity() + boundary_pair_acceleration_.capacity() +
          predicted_velocity_.capacity() + boundary_pair_predicted_velocity_.capacity()) *
             sizeof(Vec2);
}

}  // namespace sphwall
