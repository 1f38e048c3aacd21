#include "physics/strain_rate.hpp"

#include "core/parallel.hpp"

namespace sphwall {

void StrainRate::add_rates(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  // m_j/ρ_j once per particle rather than once per pair.
  volume_.resize(p.soil_count());
  for_each_particle(p.soil_count(), [&](std::size_t i) { volume_[i] = p.mass[i] / p.density[i]; });
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    // Velocity gradient L_αβ = Σ_j (m_j/ρ_j)(v_j − v_i)^α ∂_β W_ij, accumulated entry by entry
    // (a 2×2 accumulator held in registers; Eigen's outer-product update stores it to memory
    // every pair when vectorised).
    const Vec2 xi = p.position[i];
    const Vec2 vi = p.velocity[i];
    double lxx = 0.0, lxy = 0.0, lyx = 0.0, lyy = 0.0;
    auto add_pair = [&](double volume, const Vec2& vj, const Vec2& grad) {
      const double dvx = volume * (vj.x() - vi.x()), dvy = volume * (vj.y() - vi.y());
      lxx += dvx * grad.x();
      lxy += dvx * grad.y();
      lyx += dvy * grad.x();
      lyy += dvy * grad.y();
    };
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      add_pair(volume_[e.j], p.velocity[e.j], e.grad(xi - p.position[e.j]));
    }
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    const double volume_i = volume_[i];  // dummy mirrors m and ρ of i
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      add_pair(volume_i, ctx.boundary_pair_velocity[k++], e.grad(xi - p.position[e.j]));
    }
    Mat2 rate;
    rate << lxx, 0.5 * (lxy + lyx), 0.5 * (lxy + lyx), lyy;
    p.strain_rate[i] += rate;
    p.spin[i] += 0.5 * (lxy - lyx);
  });
}

}  // namespace sphwall
