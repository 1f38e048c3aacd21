// Explicit time step (physics.md §8) and the cheap per-step scan it needs:
//   Δt = C h / (c_max + |v|max),  Δt ≤ 0.25 √(h / |a|max).
// The same scan finds the first non-finite velocity, acceleration, density or stress.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/particles.hpp"

namespace sphwall {

struct ParticleScan {
  double max_speed = 0.0;
  double max_acceleration = 0.0;
  double max_sound_speed = 0.0;
  double kinetic_energy = 0.0;  // per unit thickness, J/m
  std::optional<std::size_t> bad_particle;
  std::string bad_quantity;
};

ParticleScan scan_particles(const ParticleSet& particles);

double stable_time_step(const ParticleScan& scan, double h, double cfl);

}  // namespace sphwall
