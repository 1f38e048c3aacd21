// An effect is one piece of physics: it says which phases of a step it takes part in and how
// (its Capabilities) and supplies the formula. The solver owns the loop, the order of the
// phases and how work is scheduled (docs/method.md §16); it calls only the declared phases.
// What an effect may add besides the physics (time-series columns, a health check, state
// carried between steps) are the separate interfaces below; an effect implements those it has.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/series_column.hpp"
#include "model/effect_state.hpp"
#include "model/health_violation.hpp"
#include "model/materials/material.hpp"
#include "model/step_context.hpp"

namespace sphwall {

enum class Phase {
  Kick,     // with the soil's half-step velocity updates (rigid bodies)
  Drift,    // with the soil's position update, before the neighbour search (rigid bodies)
  Prepare,  // after the neighbour search, before any rate (e.g. dummy velocities per pair)
  Rates,    // density rate, strain rate and spin
  Forces,   // accelerations
};

// How an effect writes the field of its phase: the Rates phase's rates and the Forces phase's
// accelerations are not cleared between steps, so the first effect of each of those phases
// must set them (Write::Sets) and every later one adds (Write::Adds); the solver refuses any
// other order.
enum class Write { Adds, Sets };

// What the solver may know of an effect to schedule it; nothing here is physics.
struct Capabilities {
  std::vector<Phase> phases;
  Write writes = Write::Adds;
  // It reads W_ij itself (NeighbourRows::value), not only ∇W: the rows then hold it too.
  bool reads_kernel_values = false;
  // Its Prepare or Rates work on a soil particle reads the neighbour rows of that particle
  // only (its partners' positions, velocities and masses, but not their rows), so the solver
  // may run it block by block (begin_blocks once, then run_block on blocks of particles from
  // any thread) right after it refreshed those rows.
  bool runs_in_blocks = false;
  // A Rates pass that calls StepContext::after_rates, when set, on every soil particle once
  // its rates are complete (the solver then runs the stress update there).
  bool runs_stress_update = false;
  // Its Forces work begins with work on each soil particle that reads only that particle's own
  // state as the stress update left it (e.g. σ_i/ρ_i²): the solver may run that part block by
  // block right after each block's stress update (begin_preparation_blocks once, then
  // prepare_block on every block from any thread), and forces() then does the rest.
  bool prepares_after_stress_update = false;
  // Its Forces work adds pair accelerations from dummies (StepContext::
  // boundary_pair_acceleration), or reads them to load a body or boundary that owns dummies.
  // The solver runs every writer before any reader.
  bool writes_dummy_pair_forces = false;
  bool reads_dummy_pair_forces = false;
  // Its Forces work reads StepContext::predicted_velocity and the dummies' from it: the solver
  // then predicts them every step.
  bool reads_predicted_velocity = false;

  bool uses(Phase p) const {
    for (Phase q : phases) {
      if (q == p) return true;
    }
    return false;
  }
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;
  virtual Capabilities capabilities() const = 0;

  // The phases' work; each is called only for a phase in capabilities().phases.
  virtual void kick(StepContext&, double /*half_dt*/) {}
  virtual void drift(StepContext&, double /*dt*/) {}
  virtual void prepare(StepContext&) {}
  virtual void rates(StepContext&) {}   // sets or adds dρ/dt, ε̇ and ω̇ (Capabilities::writes)
  virtual void forces(StepContext&) {}  // sets or adds the accelerations
  // Block by block (Capabilities::runs_in_blocks): the Prepare or Rates work as begin_blocks
  // once, serially, then run_block on blocks [begin, end) from any thread.
  virtual void begin_blocks(StepContext&) {}
  virtual void run_block(StepContext&, std::size_t /*begin*/, std::size_t /*end*/) {}
  // The Forces work's preparation block by block (Capabilities::prepares_after_stress_update).
  virtual void begin_preparation_blocks(StepContext&) {}
  virtual void prepare_block(StepContext&, std::size_t /*begin*/, std::size_t /*end*/) {}

  // The largest time step, in s, at which this effect's own dynamics stay stable and resolved
  // in the state `ctx` shows (its time; its dt is the step that led there, 0 before the
  // first): an effect that needs a bound on Δt, e.g. a stiff contact whose oscillation must
  // span many steps, returns it. The solver steps by the smallest of the soil's limits
  // (docs/method.md §17) and every effect's. +infinity (the default): no limit of its own.
  // Any other value must be positive; it is asked once per step, after the step's last kick.
  virtual double max_time_step(const StepContext& /*ctx*/) const {
    return std::numeric_limits<double>::infinity();
  }
};

// Columns an effect adds to the run's time series, and their values now.
class WritesSeries {
 public:
  virtual ~WritesSeries() = default;
  virtual std::vector<SeriesColumn> series_columns() const = 0;
  virtual void append_series(std::vector<double>& row) const = 0;
};

// A health check after a step for what only this effect knows, e.g. soil inside its solid.
// Cheap: once per step, over particles next to the effect's solid.
class ChecksHealth {
 public:
  virtual ~ChecksHealth() = default;
  virtual std::optional<HealthViolation> check_health(const StepContext&,
                                                      const HealthLimits&) const = 0;
};

// Material properties that change in time (a strength reduction): called by the solver in
// every step, before the stress update, with the time the step ends at; the materials are
// those of the scene, by index (Scene::materials), and hold only what is a function of time.
class AdjustsMaterials {
 public:
  virtual ~AdjustsMaterials() = default;
  virtual void adjust_materials(double time, std::vector<std::unique_ptr<Material>>& materials) = 0;
};

// An effect that can hold the run's clock for a step: a quasi-static stage advanced in
// equilibrium (docs/method.md §15a, eq. 15a.3). A held step is taken with the stable Δt, not
// cut at the next output, and the time stands still, so every schedule of load stands still
// with it while the soil and the walls move towards equilibrium. Asked once before each step.
class HoldsTime {
 public:
  virtual ~HoldsTime() = default;
  virtual bool holds_time() const = 0;
};

// Mass scaling of a quasi-static stage (docs/method.md §15a, eq. 15a.4): the soil's inertia is
// β times its mass at `time` (its accelerations already divided by β), so its Courant limit is
// √β times the unscaled one. Asked by the time step.
class ScalesInertia {
 public:
  virtual ~ScalesInertia() = default;
  virtual double soil_inertia(double time) const = 0;
};

// State carried from step to step, for checkpoints; per-soil-particle state is permuted when
// the solver reorders the soil (slot k then holds the particle that was at order[k]).
class CarriesState {
 public:
  virtual ~CarriesState() = default;
  virtual void save_state(EffectState& out) const = 0;
  virtual void restore_state(const EffectState& in) = 0;
  virtual void reorder_soil(const std::vector<int>& /*order*/) {}
};

}  // namespace sphwall
