#include "integrators/time_loop.hpp"

#include "core/parallel.hpp"

namespace sphwall {

namespace {

class ScopedTimer {
 public:
  explicit ScopedTimer(PhaseTimer& t) : t_(t), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    t_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    ++t_.calls;
  }

 private:
  PhaseTimer& t_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

TimeLoop::TimeLoop(ParticleSet& particles, std::vector<std::unique_ptr<Material>> materials,
                   std::vector<ActiveEffect> effects, std::unique_ptr<Kernel> kernel,
                   const Box& grid_box, double cfl, ScanLimits scan_limits,
                   HealthChecks health)
    : particles_(particles),
      materials_(std::move(materials)),
      effects_(std::move(effects)),
      kernel_(std::move(kernel)),
      grid_(grid_box, kernel_->support_radius()),
      cfl_(cfl),
      scan_limits_(std::move(scan_limits)),
      health_(std::move(health)) {
  for (const auto& e : effects_) timers_.push_back({std::string(e.effect->name()), e.reason});
  neighbour_timer_ = timers_.size();
  timers_.push_back({"neighbour_search", "core"});
  stress_timer_ = timers_.size();
  timers_.push_back({"stress_update", "core"});
  integration_timer_ = timers_.size();
  timers_.push_back({"integration", "core"});
  health_timer_ = timers_.size();
  timers_.push_back({"health_checks", "core"});
}

StepContext TimeLoop::context(double dt) {
  return StepContext{particles_, neighbours_, *kernel_, boundary_pair_velocity_, time_, dt};
}

void TimeLoop::run_phase(Phase phase, StepContext& ctx) {
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    Effect& e = *effects_[k].effect;
    if (!e.uses(phase)) continue;
    ScopedTimer timer(timers_[k]);
    switch (phase) {
      case Phase::Kick: e.kick(ctx, 0.5 * ctx.dt); break;
      case Phase::Drift: e.drift(ctx, ctx.dt); break;
      case Phase::Prepare: e.prepare(ctx); break;
      case Phase::Rates: e.add_rates(ctx); break;
      case Phase::Forces: e.add_forces(ctx); break;
    }
  }
}

void TimeLoop::neighbour_search() {
  ScopedTimer timer(timers_[neighbour_timer_]);
  grid_.build(particles_.position);
  build_neighbour_lists(particles_.position, particles_.soil_count(), grid_, *kernel_, neighbours_);
  boundary_pair_velocity_.resize(neighbours_.boundary.total(), Vec2::Zero());
}

void TimeLoop::compute_forces(StepContext& ctx) {
  {
    ScopedTimer timer(timers_[integration_timer_]);
    for_each_particle(particles_.soil_count(),
                      [&](std::size_t i) { particles_.acceleration[i].setZero(); });
  }
  run_phase(Phase::Forces, ctx);
}

void TimeLoop::initialise() {
  neighbour_search();
  StepContext ctx = context(0.0);
  run_phase(Phase::Prepare, ctx);
  compute_forces(ctx);
  scan_ = scan_particles(particles_, &scan_limits_);
  reference_dt_ = stable_time_step(scan_, kernel_->smoothing_length(), cfl_);
}

void TimeLoop::resume(const State& state) {
  time_ = state.time;
  steps_ = state.steps;
  last_dt_ = state.last_dt;
  reference_dt_ = state.reference_dt;
  neighbour_search();
  scan_ = scan_particles(particles_, &scan_limits_);
}

void TimeLoop::update_stress_and_density(double dt) {
  ScopedTimer timer(timers_[stress_timer_]);
  ParticleSet& p = particles_;
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    p.density[i] += dt * p.density_rate[i];
    p.stress[i] = materials_[p.material_id[i]]->update(p.stress[i], p.strain_rate[i], p.spin[i], dt,
                                                       p.material_state[i]);
  });
}

void TimeLoop::step(double max_dt) {
  ParticleSet& p = particles_;
  const double h = kernel_->smoothing_length();
  double dt;
  {
    ScopedTimer timer(timers_[integration_timer_]);
    dt = std::min(stable_time_step(scan_, h, cfl_), max_dt);
    for_each_particle(p.soil_count(), [&](std::size_t i) {
      p.velocity[i] += 0.5 * dt * p.acceleration[i];
      p.position[i] += dt * p.velocity[i];
      p.density_rate[i] = 0.0;
      p.strain_rate[i].setZero();
      p.spin[i] = 0.0;
    });
  }
  {
    StepContext before = context(dt);
    run_phase(Phase::Kick, before);
    run_phase(Phase::Drift, before);
  }
  neighbour_search();
  time_ += dt;
  StepContext ctx = context(dt);
  run_phase(Phase::Prepare, ctx);
  run_phase(Phase::Rates, ctx);
  update_stress_and_density(dt);
  compute_forces(ctx);
  {
    ScopedTimer timer(timers_[integration_timer_]);
    for_each_particle(p.soil_count(),
                      [&](std::size_t i) { p.velocity[i] += 0.5 * dt * p.acceleration[i]; });
  }
  run_phase(Phase::Kick, ctx);
  {
    ScopedTimer timer(timers_[integration_timer_]);
    scan_ = scan_particles(p, &scan_limits_);
  }
  ++steps_;
  last_dt_ = dt;
  ScopedTimer timer(timers_[health_timer_]);
  health_.after_step(scan_, ctx, effects_, steps_, stable_time_step(scan_, h, cfl_),
                     reference_dt_);
}

}  // namespace sphwall
