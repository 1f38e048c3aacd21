#include "physics/artificial_viscosity.hpp"

#include "core/parallel.hpp"

namespace sphwall {

double ArtificialViscosity::pi(const Vec2& xij, const Vec2& vij, double c_mean, double rho_mean,
                               double h) const {
  const double vx = vij.dot(xij);
  if (vx >= 0.0) return 0.0;
  const double mu = h * vx / (xij.squaredNorm() + 0.01 * h * h);
  return (-alpha_ * c_mean * mu + beta_ * mu * mu) / rho_mean;
}

void ArtificialViscosity::add_forces(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  const double h = ctx.kernel.smoothing_length();
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    Vec2 a = Vec2::Zero();
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const double c = 0.5 * (p.sound_speed[i] + p.sound_speed[e.j]);
      const double rho = 0.5 * (p.density[i] + p.density[e.j]);
      a -= p.mass[e.j] *
           pi(p.position[i] - p.position[e.j], p.velocity[i] - p.velocity[e.j], c, rho, h) *
           e.grad;
    }
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2 vij = p.velocity[i] - ctx.boundary_pair_velocity[k++];
      a -= p.mass[i] * pi(p.position[i] - p.position[e.j], vij, p.sound_speed[i], p.density[i], h) *
           e.grad;
    }
    p.acceleration[i] += a;
  });
}

}  // namespace sphwall
