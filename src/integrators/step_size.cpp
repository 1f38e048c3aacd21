#include "integrators/step_size.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sphwall {

namespace {
const char* first_non_finite(const ParticleSet& p, std::size_t i) {
  if (!p.velocity[i].allFinite()) return "velocity";
  if (!p.acceleration[i].allFinite()) return "acceleration";
  if (!std::isfinite(p.density[i]) || p.density[i] <= 0.0) return "density";
  if (!p.stress[i].plane.allFinite() || !std::isfinite(p.stress[i].zz)) return "stress";
  return nullptr;
}
}  // namespace

ParticleScan scan_particles(const ParticleSet& p) {
  ParticleScan s;
  const long n = static_cast<long>(p.soil_count());
  double v2 = 0.0, a2 = 0.0, c = 0.0;
  long bad = n;
#pragma omp parallel for schedule(static) reduction(max : v2, a2, c) reduction(min : bad)
  for (long i = 0; i < n; ++i) {
    v2 = std::max(v2, p.velocity[i].squaredNorm());
    a2 = std::max(a2, p.acceleration[i].squaredNorm());
    c = std::max(c, p.sound_speed[i]);
    if (first_non_finite(p, static_cast<std::size_t>(i))) bad = std::min(bad, i);
  }
  // Kinetic energy summed in a fixed order so it does not depend on the thread count.
  double ke = 0.0;
  for (long i = 0; i < n; ++i) ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  s.max_speed = std::sqrt(v2);
  s.max_acceleration = std::sqrt(a2);
  s.max_sound_speed = c;
  s.kinetic_energy = ke;
  if (bad < n) {
    s.bad_particle = static_cast<std::size_t>(bad);
    s.bad_quantity = first_non_finite(p, static_cast<std::size_t>(bad));
  }
  return s;
}

double stable_time_step(const ParticleScan& scan, double h, double cfl) {
  double dt = cfl * h / (scan.max_sound_speed + scan.max_speed);
  if (scan.max_acceleration > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / scan.max_acceleration));
  return dt;
}

}  // namespace sphwall
