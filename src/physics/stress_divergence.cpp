#include "physics/stress_divergence.hpp"

#include "core/parallel.hpp"
#include "physics/dummy_boundary.hpp"

namespace sphwall {

void StressDivergence::add_forces(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  // σ/ρ² once per particle rather than once per pair.
  stress_over_density2_.resize(p.soil_count());
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    stress_over_density2_[i] = p.stress[i].plane / (p.density[i] * p.density[i]);
  });
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    const Mat2& si = stress_over_density2_[i];
    Vec2 a = Vec2::Zero();
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const Mat2& sj = stress_over_density2_[e.j];
      a += p.mass[e.j] * (si + sj) * e.grad(p.position[i] - p.position[e.j]);
    }
    const std::size_t first_dummy = p.soil_count();
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const std::size_t b = static_cast<std::size_t>(e.j) - first_dummy;
      const Mat2 sb = dummy_stress(si, p.boundary_reflection[b], p.boundary_slip[b]);
      a += p.mass[i] * (si + sb) * e.grad(p.position[i] - p.position[e.j]);
    }
    p.acceleration[i] += a;
  });
}

}  // namespace sphwall
