#include "solver/step_size.hpp"

#include "core/time_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sphwall {

namespace {

// Check 1, non-finite values: NaN or ±inf in any evolving field (or a non-positive density).
const char* first_non_finite(const ParticleSet& p, std::size_t i) {
  if (!p.position[i].allFinite()) return "position";
  if (!p.velocity[i].allFinite()) return "velocity";
  if (!p.acceleration[i].allFinite()) return "acceleration";
  if (!std::isfinite(p.density[i]) || p.density[i] <= 0.0) return "density";
  if (!p.stress[i].plane.allFinite() || !std::isfinite(p.stress[i].zz)) return "stress";
  return nullptr;
}

// Check 1 in one test a particle, as the scan makes it every step: a sum of every field is
// finite when each one is (it could overflow only with a field beyond 1e307, and then the
// field-by-field test decides), and it is NaN or infinite when any one is.
bool finite_and_positive(const ParticleSet& p, std::size_t i) {
  const double sum = p.position[i].sum() + p.velocity[i].sum() + p.acceleration[i].sum() +
                     p.density[i] + p.stress[i].plane.sum() + p.stress[i].zz;
  return (std::isfinite(sum) && p.density[i] > 0.0) || !first_non_finite(p, i);
}

// Check 2, leaving the domain: the soil must stay inside the scene's [domain].
bool outside(const Box& b, const Vec2& x) {
  return !(x.x() >= b.min.x() && x.x() <= b.max.x() && x.y() >= b.min.y() && x.y() <= b.max.y());
}

// Check 3, density change: weakly compressible SPH holds while ρ/ρ0 − 1 stays small in
// compression; in expansion only a wide bound, as particles of a splash thin out by continuity
// without harm.
double density_change(const ParticleSet& p, const ScanLimits& l, std::size_t i) {
  return p.density[i] / l.reference_density[p.material_id[i]] - 1.0;
}

ScanFailure classify(const ParticleSet& p, const ScanLimits* l, std::size_t i) {
  if (!finite_and_positive(p, i)) return ScanFailure::NonFinite;
  if (!l) return ScanFailure::None;
  if (outside(l->domain, p.position[i])) return ScanFailure::OutsideDomain;
  const double change = density_change(p, *l, i);
  if (change > l->max_compression || -change > l->max_expansion) return ScanFailure::DensityChange;
  return ScanFailure::None;
}

std::string describe(const ParticleSet& p, const ScanLimits* l, std::size_t i, ScanFailure f) {
  switch (f) {
    case ScanFailure::NonFinite: return fmt::format("non-finite {}", first_non_finite(p, i));
    case ScanFailure::OutsideDomain:
      return fmt::format("position ({:.4g}, {:.4g}) m outside the domain [{:g}, {:g}] x [{:g}, {:g}]",
                         p.position[i].x(), p.position[i].y(), l->domain.min.x(),
                         l->domain.max.x(), l->domain.min.y(), l->domain.max.y());
    case ScanFailure::DensityChange:
      return fmt::format("density {:.6g} kg/m^3, {:+.1f} % from rho0 (bounds {:+.3g} %, {:+.3g} %)",
                         p.density[i], 100.0 * density_change(p, *l, i),
                         -100.0 * l->max_expansion, 100.0 * l->max_compression);
    case ScanFailure::None: break;
  }
  return {};
}

// The scan over all soil particles; before_reading(i) runs first on each (the final half kick,
// or nothing).
template <class BeforeReading>
ParticleScan scan(const ParticleSet& p, const ScanLimits* limits, BeforeReading before_reading) {
  ParticleScan s;
  const long n = static_cast<long>(p.soil_count());
  double v2 = 0.0, a2 = 0.0, c = 0.0;
  long bad = n;
  // The kinetic energy is summed in fixed blocks of particles, each in particle order, and
  // the block sums in block order: the same sum for any thread count, in the same parallel
  // pass as the maxima.
  constexpr long kBlock = 4096;
  const long blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> block_energy(static_cast<std::size_t>(blocks), 0.0);
  // max and min are exact in any order: these reductions do not depend on the thread count.
#pragma omp parallel for schedule(static) reduction(max : v2, a2, c) reduction(min : bad)
  for (long b = 0; b < blocks; ++b) {
    double energy = 0.0;
    for (long i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      before_reading(static_cast<std::size_t>(i));
      const double speed2 = p.velocity[i].squaredNorm();
      v2 = std::max(v2, speed2);
      a2 = std::max(a2, p.acceleration[i].squaredNorm());
      c = std::max(c, p.sound_speed[i]);
      energy += 0.5 * p.mass[i] * speed2;
      if (classify(p, limits, static_cast<std::size_t>(i)) != ScanFailure::None) {
        bad = std::min(bad, i);
      }
    }
    block_energy[static_cast<std::size_t>(b)] = energy;
  }
  double ke = 0.0;
  for (double e : block_energy) ke += e;
  s.max_speed = std::sqrt(v2);
  s.max_acceleration = std::sqrt(a2);
  s.max_sound_speed = c;
  s.kinetic_energy = ke;
  if (bad < n) {
    const auto i = static_cast<std::size_t>(bad);
    s.bad_particle = i;
    s.failure = classify(p, limits, i);
    s.bad_quantity = describe(p, limits, i, s.failure);
  }
  return s;
}

}  // namespace

ParticleScan scan_particles(const ParticleSet& p, const ScanLimits* limits) {
  return scan(p, limits, [](std::size_t) {});
}

ParticleScan kick_and_scan(ParticleSet& p, double half_dt, const ScanLimits* limits) {
  return scan(p, limits, [&](std::size_t i) { p.velocity[i] += half_dt * p.acceleration[i]; });
}

double stable_time_step(const ParticleScan& scan, double h, double cfl, double inertia) {
  double dt = courant_time_step(cfl, h, scan.max_sound_speed / std::sqrt(inertia) + scan.max_speed);
  if (scan.max_acceleration > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / scan.max_acceleration));
  return dt;
}

}  // namespace sphwall
