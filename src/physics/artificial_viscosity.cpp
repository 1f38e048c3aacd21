#include "physics/artificial_viscosity.hpp"

#include <algorithm>

#include "core/parallel.hpp"

namespace sphwall {

double ArtificialViscosity::pi(const Vec2& xij, const Vec2& vij, double c_mean, double rho_mean,
                               double h) const {
  // Approaching pairs only: μ = 0 (and so Π = 0) when v_ij·x_ij ≥ 0. Written without a branch,
  // which neighbour rows would mispredict half the time.
  // With d = r² + 0.01 h² and μ = h v·x / d: Π = h v·x (−α c̄ d + β h v·x) / (d² ρ̄), one
  // division a pair.
  const double vx = std::min(vij.dot(xij), 0.0);
  const double d = xij.squaredNorm() + 0.01 * h * h;
  return h * vx * (-alpha_ * c_mean * d + beta_ * h * vx) / (d * d * rho_mean);
}

void ArtificialViscosity::add_forces(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  const double h = ctx.kernel.smoothing_length();
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    Vec2 a = Vec2::Zero();
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const double c = 0.5 * (p.sound_speed[i] + p.sound_speed[e.j]);
      const double rho = 0.5 * (p.density[i] + p.density[e.j]);
      const Vec2 xij = p.position[i] - p.position[e.j];
      a -= p.mass[e.j] * pi(xij, p.velocity[i] - p.velocity[e.j], c, rho, h) * e.grad(xij);
    }
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2 vij = p.velocity[i] - ctx.boundary_pair_velocity[k++];
      const Vec2 xij = p.position[i] - p.position[e.j];
      a -= p.mass[i] * pi(xij, vij, p.sound_speed[i], p.density[i], h) * e.grad(xij);
    }
    p.acceleration[i] += a;
  });
}

}  // namespace sphwall
