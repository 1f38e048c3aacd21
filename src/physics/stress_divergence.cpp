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
    const Vec2 xi = p.position[i];
    // a_i += m_j (S_i + S_j)·∇W_ij, S = σ/ρ², accumulated as scalars (Eigen's 2×2 temporaries
    // would go through memory every pair).
    double ax = 0.0, ay = 0.0;
    auto add_pair = [&](double mass, const Mat2& sj, const Vec2& grad) {
      ax += mass * ((si(0, 0) + sj(0, 0)) * grad.x() + (si(0, 1) + sj(0, 1)) * grad.y());
      ay += mass * ((si(1, 0) + sj(1, 0)) * grad.x() + (si(1, 1) + sj(1, 1)) * grad.y());
    };
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      add_pair(p.mass[e.j], stress_over_density2_[e.j], e.grad(xi - p.position[e.j]));
    }
    const std::size_t first_dummy = p.soil_count();
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const std::size_t b = static_cast<std::size_t>(e.j) - first_dummy;
      add_pair(p.mass[i], dummy_stress(si, p.boundary_reflection[b], p.boundary_slip[b]),
               e.grad(xi - p.position[e.j]));
    }
    p.acceleration[i] += Vec2(ax, ay);
  });
}

}  // namespace sphwall
