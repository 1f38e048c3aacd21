#include "physics/strain_rate.hpp"

#include "core/parallel.hpp"

namespace sphwall {

void StrainRate::add_rates(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  // m_j/ρ_j once per particle rather than once per pair.
  volume_.resize(p.soil_count());
  for_each_particle(p.soil_count(), [&](std::size_t i) { volume_[i] = p.mass[i] / p.density[i]; });
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    // Velocity gradient L_αβ = Σ_j (m_j/ρ_j)(v_j − v_i)^α ∂_β W_ij.
    Mat2 L = Mat2::Zero();
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const Vec2 grad = e.grad(p.position[i] - p.position[e.j]);
      L += volume_[e.j] * (p.velocity[e.j] - p.velocity[i]) * grad.transpose();
    }
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    const double volume_i = volume_[i];  // dummy mirrors m and ρ of i
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2 grad = e.grad(p.position[i] - p.position[e.j]);
      L += volume_i * (ctx.boundary_pair_velocity[k++] - p.velocity[i]) * grad.transpose();
    }
    p.strain_rate[i] += 0.5 * (L + L.transpose());
    p.spin[i] += 0.5 * (L(0, 1) - L(1, 0));
  });
}

}  // namespace sphwall
