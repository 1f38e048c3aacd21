// Explicit time step (docs/method.md §17) and the cheap per-step scan it needs:
//   Δt = C h / (c_max + |v|max),  Δt ≤ 0.25 √(h / |a|max).
// The same pass carries the per-particle health checks (health_checks.hpp): the first soil
// particle with a non-finite value, outside the domain, or whose density left its bounds.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/neighbour_grid.hpp"
#include "core/particles.hpp"

namespace sphwall {

// What the per-particle checks of the scan compare against.
struct ScanLimits {
  Box domain;                              // soil must stay inside (scene [domain])
  std::vector<double> reference_density;   // ρ0 per material id
  double max_compression{};               // ρ/ρ0 − 1 allowed (health.max_compression)
  double max_expansion{};                 // 1 − ρ/ρ0 allowed (health.max_expansion)
};

enum class ScanFailure { None, NonFinite, OutsideDomain, DensityChange };

struct ParticleScan {
  double max_speed = 0.0;
  double max_acceleration = 0.0;
  double max_sound_speed = 0.0;
  double kinetic_energy = 0.0;  // per unit thickness, J/m
  std::optional<std::size_t> bad_particle;  // the lowest-numbered failing particle
  ScanFailure failure = ScanFailure::None;
  std::string bad_quantity;
};

// Without limits only non-finite values are checked.
ParticleScan scan_particles(const ParticleSet& particles, const ScanLimits* limits = nullptr);
// The last half kick of a step, v += (Δt/2) a (docs/method.md §16, kick–drift–kick), in the same
// pass as the scan: each particle is kicked, then scanned.
ParticleScan kick_and_scan(ParticleSet& particles, double half_dt, const ScanLimits* limits);

// `inertia`: β of mass scaling (docs/method.md eq. 15a.4), the waves √β slower.
double stable_time_step(const ParticleScan& scan, double h, double cfl, double inertia = 1.0);

}  // namespace sphwall
