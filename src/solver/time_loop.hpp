// The time loop: kick–drift–kick leapfrog (Bui et al. 2008 integrate with leapfrog) that owns
// the order of the phases of a step:
//   1. Δt from the current state            5. Rates phase: dρ/dt, ε̇, ω̇
//   2. kick  v += ½Δt a                       6. ρ += Δt dρ/dt, σ ← material update
//   3. drift x += Δt v                        7. Forces phase: a
//   4. neighbour search, Prepare phase        8. kick  v += ½Δt a
// The loop schedules the work from the effects' Capabilities (model/effect.hpp): it runs step 6
// inside the Rates phase's pass, block by block, when the last Rates effect can
// (runs_stress_update): its time is then that pass's (timer "<pass>+stress_update"), else a
// pass and timer of its own. And when every Prepare and Rates effect can (runs_in_blocks),
// step 4's refresh, the Prepare phase and steps 5–6 go block by block, each block's stages one
// after the other. Either way the results are bit for bit those of the steps one after the
// other (docs/method.md §16).
// The neighbour search reorders the soil particles by cell when it rebuilds (verlet_search);
// effects that keep per-particle state between steps are told (CarriesState::reorder_soil).
// Rigid bodies take part in the kicks (Kick phase) and the drift (Drift phase).
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "core/kernel.hpp"
#include "core/neighbour_grid.hpp"
#include "core/particles.hpp"
#include "core/verlet_search.hpp"
#include "model/active_effect.hpp"
#include "model/materials/material.hpp"
#include "solver/health_checks.hpp"
#include "solver/phase_timer.hpp"
#include "solver/step_size.hpp"

namespace sphwall {

class TimeLoop {
 public:
  // Throws std::logic_error when the effects' order breaks the rule of Write (an effect that
  // adds to a phase's field before the one that sets it).
  TimeLoop(ParticleSet& particles, std::vector<std::unique_ptr<Material>> materials,
           std::vector<ActiveEffect> effects, std::unique_ptr<Kernel> kernel, const Box& grid_box,
           double cfl, ScanLimits scan_limits, HealthChecks health,
           double skin_over_h = kDefaultVerletSkinOverH);

  // Neighbours and accelerations of the initial state.
  void initialise();
  // One step of next_dt(), at most `max_dt` (> 0) long; a held step (HoldsTime) takes next_dt()
  // whole and leaves time() where it was. Throws NumericalFailure
  // (health_checks.hpp), and std::logic_error when max_dt is not positive or neither the
  // soil, an effect nor max_dt bounds the step (no soil, no effect limit and max_dt infinite).
  void step(double max_dt);

  // What the loop itself carries from step to step (besides particles and effects).
  struct State {
    double time = 0.0;
    std::size_t steps = 0;
    double last_dt = 0.0;
    double reference_dt = 0.0;  // stable Δt of the initial state, for the collapse check
  };
  State state() const { return {time_, steps_, last_dt_, reference_dt_}; }
  // Continues from a checkpoint: particles (accelerations included) and effect states must
  // already hold what the step ended with, `search` the neighbour candidates it had. Refreshes
  // the neighbours and the scan from them and computes no force, so the next step is the one
  // an uninterrupted run would take, summing every pair in the same order.
  void resume(const State& state, const VerletNeighbourSearch::State& search);

  double time() const { return time_; }
  std::size_t steps() const { return steps_; }
  // Whether the last step was held: taken with the time standing still (effect.hpp, HoldsTime).
  bool last_step_held() const { return last_held_; }
  double last_dt() const { return last_dt_; }
  // The stable step from the current state (docs/method.md §17): the smallest of the soil's
  // Courant and force limits (+infinity without soil) and every effect's max_time_step
  // (model/effect.hpp). The next step takes it, capped by its max_dt.
  double next_dt() const { return next_dt_; }
  const ParticleScan& last_scan() const { return scan_; }
  const Kernel& kernel() const { return *kernel_; }
  const NeighbourLists& neighbours() const { return neighbours_; }
  const VerletNeighbourSearch& search() const { return search_; }
  // Bytes held by the particle arrays, neighbour lists and search structures.
  std::size_t memory_bytes() const;
  const std::vector<ActiveEffect>& effects() const { return effects_; }
  std::vector<ActiveEffect>& effects() { return effects_; }
  // Effect timers plus the solver's own phases (neighbour search, stress update unless a pass
  // runs it, integration).
  const std::vector<PhaseTimer>& timers() const { return timers_; }

 private:
  void check_write_order() const;
  void run_phase(Phase phase, StepContext& ctx);
  void neighbour_search();
  void rebuild_if_needed();
  void size_boundary_pair_arrays();
  void predict_velocities(double dt);
  void refresh_prepare_and_rates(StepContext& ctx, const ParticleUpdate& update);
  void update_stress_and_density(double dt);
  StepContext context(double dt);
  // The stable step from the last scan and the effects' limits in the state `ctx` shows.
  double stable_step(const StepContext& ctx) const;

  ParticleSet& particles_;
  std::vector<std::unique_ptr<Material>> materials_;
  std::vector<ActiveEffect> effects_;
  std::vector<Capabilities> capabilities_;  // of effects_, asked once
  std::vector<AdjustsMaterials*> material_adjusters_;  // the effects_ that adjust materials
  std::vector<const HoldsTime*> time_holders_;          // the effects_ that can hold the clock
  std::vector<const ScalesInertia*> inertia_scalers_;   // the effects_ that scale the soil's inertia
  std::unique_ptr<Kernel> kernel_;
  VerletNeighbourSearch search_;
  NeighbourLists neighbours_;
  std::vector<Vec2> boundary_pair_velocity_;
  // v^{n+½} + ½Δt a^n of the soil and its dummies' mirror, when an effect reads them (eq. 16.1).
  bool predicts_velocity_ = false;
  std::vector<Vec2> predicted_velocity_;
  std::vector<Vec2> boundary_pair_predicted_velocity_;
  std::vector<Vec2> boundary_pair_acceleration_;  // StepContext::boundary_pair_acceleration
  double cfl_;
  ScanLimits scan_limits_;
  HealthChecks health_;

  double time_ = 0.0;
  double reference_dt_ = 0.0;
  double last_dt_ = 0.0;
  double next_dt_ = 0.0;
  std::size_t steps_ = 0;
  bool last_held_ = false;
  ParticleScan scan_;
  std::vector<PhaseTimer> timers_;  // effects first, in effects_ order, then the solver's own
  std::size_t neighbour_timer_, stress_timer_, integration_timer_, health_timer_;
  // Index of the effect whose pass runs the stress update, or effects_.size() for none.
  std::size_t stress_update_effect_;
  // Whether the rows are refreshed and the Prepare and Rates phases run block by block.
  bool pipeline_ = false;
  // Soil particles a block of that pipeline: the block's rows and fields (about 0.1 MB) stay
  // in the second-level cache from the refresh to the stress update.
  static constexpr std::size_t kPipelineBlock = 256;
};

}  // namespace sphwall
