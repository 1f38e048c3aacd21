#include "physics/artificial_viscosity.hpp"

#include <algorithm>

#include "core/parallel.hpp"

namespace sphwall {

ArtificialViscosity::Fraction ArtificialViscosity::pi_fraction(const Vec2& xij, const Vec2& vij,
                                                             double c_mean, double rho_mean,
                                                             double h) const {
  // Approaching pairs only: μ = 0 (and so Π = 0) when v_ij·x_ij ≥ 0. Written without a branch,
  // which neighbour rows would mispredict half the time.
  // With d = r² + 0.01 h² and μ = h v·x / d: Π = h v·x (−α c̄ d + β h v·x) / (d² ρ̄).
  const double vx = std::min(vij.dot(xij), 0.0);
  const double d = xij.squaredNorm() + 0.01 * h * h;
  return {h * vx * (-alpha_ * c_mean * d + beta_ * h * vx), d * d * rho_mean};
}

double ArtificialViscosity::pi(const Vec2& xij, const Vec2& vij, double c_mean, double rho_mean,
                               double h) const {
  const Fraction f = pi_fraction(xij, vij, c_mean, rho_mean, h);
  return f.numerator / f.denominator;
}

void ArtificialViscosity::add_forces(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  const double h = ctx.kernel.smoothing_length();
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    // dv_i/dt −= Σ_j m_j Π_ij ∇_i W_ij over a row in batches: the pairs' m_j Π_ij numerators and
    // denominators are gathered first, then divided together (packed divisions), then summed
    // in row order.
    constexpr std::size_t kBatch = 32;
    double numerator[kBatch], denominator[kBatch], grad_x[kBatch], grad_y[kBatch];
    std::size_t filled = 0;
    double ax = 0.0, ay = 0.0;
    auto flush = [&] {
      for (std::size_t b = 0; b < filled; ++b) numerator[b] /= denominator[b];
      for (std::size_t b = 0; b < filled; ++b) {
        ax -= numerator[b] * grad_x[b];
        ay -= numerator[b] * grad_y[b];
      }
      filled = 0;
    };
    auto add_pair = [&](double mass, const Fraction& f, const Vec2& grad) {
      numerator[filled] = mass * f.numerator;
      denominator[filled] = f.denominator;
      grad_x[filled] = grad.x();
      grad_y[filled] = grad.y();
      if (++filled == kBatch) flush();
    };
    const Vec2 xi = p.position[i];
    const Vec2 vi = p.velocity[i];
    const double ci = p.sound_speed[i], rhoi = p.density[i];
    for (const auto& e : ctx.neighbours.inner.row(i)) {
      const double c = 0.5 * (ci + p.sound_speed[e.j]);
      const double rho = 0.5 * (rhoi + p.density[e.j]);
      const Vec2 xij = xi - p.position[e.j];
      add_pair(p.mass[e.j], pi_fraction(xij, vi - p.velocity[e.j], c, rho, h), e.grad(xij));
    }
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2 vij = vi - ctx.boundary_pair_velocity[k++];
      const Vec2 xij = xi - p.position[e.j];
      add_pair(p.mass[i], pi_fraction(xij, vij, ci, rhoi, h), e.grad(xij));
    }
    if (filled > 0) flush();
    p.acceleration[i] += Vec2(ax, ay);
  });
}

}  // namespace sphwall
