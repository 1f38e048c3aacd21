#include "physics/continuity.hpp"

#include "core/parallel.hpp"

namespace sphwall {

void Continuity::add_rates(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    const Vec2 xi = p.position[i];
    const Vec2 vi = p.velocity[i];
    double rate = 0.0;
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const Vec2 grad = e.grad(xi - p.position[e.j]);
      rate += p.mass[e.j] * (vi - p.velocity[e.j]).dot(grad);
    }
    // Dummy partners mirror the soil particle's mass (physics.md §5).
    const std::size_t first = ctx.neighbours.boundary.begin_index(i);
    std::size_t k = first;
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2 grad = e.grad(xi - p.position[e.j]);
      rate += p.mass[i] * (vi - ctx.boundary_pair_velocity[k++]).dot(grad);
    }
    p.density_rate[i] += rate;
  });
}

}  // namespace sphwall
