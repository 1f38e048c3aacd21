#include "integrators/time_loop.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/parallel.hpp"

namespace sphwall {

namespace {

// Verlet skin s = 0.3 h: candidates reach 2.3 h, 1.32× the pairs of the support, and a rebuild
// is needed only after particles moved 0.15 h (a few hundred steps of quiet soil, some tens in
// a fast collapse at CFL 0.2).
constexpr double kNeighbourSkinOverH = 0.3;

}  // namespace

TimeLoop::TimeLoop(ParticleSet& particles, std::vector<std::unique_ptr<Material>> materials,
                   std::vector<ActiveEffect> effects, std::unique_ptr<Kernel> kernel,
                   const Box& grid_box, double cfl, ScanLimits scan_limits,
                   HealthChecks health)
    : particles_(particles),
      materials_(std::move(materials)),
      effects_(std::move(effects)),
      kernel_(std::move(kernel)),
      search_(grid_box, kernel_->support_radius(), kNeighbourSkinOverH * kernel_->smoothing_length()),
      cfl_(cfl),
      scan_limits_(std::move(scan_limits)),
      health_(std::move(health)) {
  for (const auto& e : effects_) {
    timers_.push_back({std::string(e.effect->name()), e.reason});
    neighbours_.with_kernel_values = neighbours_.with_kernel_values || e.effect->reads_kernel_values();
  }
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
  if (search_.needs_rebuild(particles_)) {
    const std::vector<int> order = search_.rebuild(particles_);
    for (auto& e : effects_) e.effect->reorder_soil(order);
  }
  search_.refresh(particles_, *kernel_, neighbours_);
  boundary_pair_velocity_.resize(neighbours_.boundary.total(), Vec2::Zero());
}

void TimeLoop::initialise() {
  neighbour_search();
  StepContext ctx = context(0.0);
  run_phase(Phase::Prepare, ctx);
  run_phase(Phase::Forces, ctx);
  ScopedTimer timer(timers_[integration_timer_]);
  scan_ = scan_particles(particles_, &scan_limits_);
  reference_dt_ = stable_time_step(scan_, kernel_->smoothing_length(), cfl_);
}

void TimeLoop::resume(const State& state, const VerletNeighbourSearch::State& search) {
  time_ = state.time;
  steps_ = state.steps;
  last_dt_ = state.last_dt;
  reference_dt_ = state.reference_dt;
  search_.restore(search);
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
  neighbour_search();
  time_ += dt;
  StepContext ctx = context(dt);
  run_phase(Phase::Prepare, ctx);
  run_phase(Phase::Rates, ctx);
  update_stress_and_density(dt);
  run_phase(Phase::Forces, ctx);
  // The bodies' half kick reads only their own forces, so the soil's can follow it, in the
  // scan's pass.
  run_phase(Phase::Kick, ctx);
  {
    ScopedTimer timer(timers_[integration_timer_]);
    scan_ = kick_and_scan(p, 0.5 * dt, &scan_limits_);
  }
  ++steps_;
  last_dt_ = dt;
  ScopedTimer timer(timers_[health_timer_]);
  health_.after_step(scan_, ctx, effects_, steps_, stable_time_step(scan_, h, cfl_),
                     reference_dt_);
}

std::size_t TimeLoop::memory_bytes() const {
  return particles_.memory_bytes() + neighbours_.memory_bytes() + search_.memory_bytes() +
         boundary_pair_velocity_.capacity() * sizeof(Vec2);
}

}  // namespace sphwall
