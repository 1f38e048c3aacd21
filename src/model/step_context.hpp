// What an effect sees during a step. Nothing here is global: the solver builds it.
#pragma once

#include <vector>

#include "core/kernel.hpp"
#include "core/neighbour_grid.hpp"
#include "core/particles.hpp"

namespace sphwall {

// Work on soil particles [begin, end) that the solver hands to a pass over the particles.
class ParticleUpdate {
 public:
  virtual ~ParticleUpdate() = default;
  virtual void operator()(std::size_t begin, std::size_t end) const = 0;
};

struct StepContext {
  ParticleSet& particles;
  const NeighbourLists& neighbours;
  const Kernel& kernel;
  // Velocity of the dummy particle for each entry of neighbours.boundary (docs/method.md §10);
  // filled in the Prepare phase by the boundary effect.
  std::vector<Vec2>& boundary_pair_velocity;
  // Acceleration of the soil particle from the dummy of each entry of neighbours.boundary:
  // the sum of every Forces-phase pair term for that pair (stress, viscosity, artificial
  // stress; docs/method.md §13). The body or boundary that owns the dummy takes −m_i times it
  // (Newton's third law), so the pair terms are written once, for the soil and the wall alike.
  // Set by the pass whose first term sets the acceleration, added to by the others.
  std::vector<Vec2>& boundary_pair_acceleration;
  double time;
  double dt;
  // The stable step this step was taken from, before the cap at the next output time
  // (docs/method.md §17): dt itself except on the short step that lands on an output time.
  // The time scale of a penalty force, whose acceleration also drives the next, full step's
  // first half kick.
  double stable_dt = 0.0;
  // The soil's velocity predicted to the end of the step, v^{n+½} + ½Δt a^n, for the Forces
  // phase's velocity-dependent terms (docs/method.md §16, eq. 16.1), and the dummy velocity of
  // each entry of neighbours.boundary from it, filled in the Prepare phase by the boundary
  // effect. Null unless an effect asks for them (Capabilities::reads_predicted_velocity).
  const std::vector<Vec2>* predicted_velocity = nullptr;
  std::vector<Vec2>* boundary_pair_predicted_velocity = nullptr;
  // Given to the pass that runs the stress update (Capabilities::runs_stress_update) when the
  // solver schedules it there: the solver's density and stress update, to be called on a block
  // of particles as soon as their rates are complete, while they are in cache. It changes
  // their density, stress and material state while the pass goes on, so a Rates-phase effect
  // reads none of them of a partner during its pass (a snapshot taken before it is fine).
  const ParticleUpdate* after_rates = nullptr;
};

}  // namespace sphwall
