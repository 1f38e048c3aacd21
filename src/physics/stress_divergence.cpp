#include "physics/stress_divergence.hpp"

#include "core/parallel.hpp"
#include "physics/dummy_boundary.hpp"

namespace sphwall {

void StressDivergence::add_forces(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    const Mat2 si = p.stress[i].plane / (p.density[i] * p.density[i]);
    Vec2 a = Vec2::Zero();
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const Mat2 sj = p.stress[e.j].plane / (p.density[e.j] * p.density[e.j]);
      a += p.mass[e.j] * (si + sj) * e.grad;
    }
    const std::size_t first_dummy = p.soil_count();
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const std::size_t b = static_cast<std::size_t>(e.j) - first_dummy;
      const Mat2 sb = dummy_stress(si, p.boundary_reflection[b], p.boundary_slip[b]);
      a += p.mass[i] * (si + sb) * e.grad;
    }
    p.acceleration[i] += a;
  });
}

}  // namespace sphwall
