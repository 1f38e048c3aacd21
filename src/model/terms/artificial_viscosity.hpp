// Monaghan artificial viscosity, paper eq. 9:
//   dv_i/dt −= Σ_j m_j Π_ij ∇_i W_ij,
//   Π_ij = (−α c̄_ij μ_ij + β μ_ij²) / ρ̄_ij  when v_ij·x_ij < 0, else 0,
//   μ_ij = h v_ij·x_ij / (r² + 0.01 h²).
// A term of the forces pass (pair_pass.hpp, soil_pair_passes.cpp), on soil and dummy partners
// alike (docs/method.md §5). v_ij is taken at the force's time: from the predicted velocities
// v^{n+½} + ½Δt a^n (eq. 16.1), or, as before step 19, from the half-step ones.
#pragma once

#include <algorithm>

#include "model/effect.hpp"
#include "model/scene.hpp"

namespace sphwall {

class ArtificialViscosity {
 public:
  ArtificialViscosity(double alpha, double beta, bool predicted_velocity = true)
      : alpha_(alpha), beta_(beta), predicted_velocity_(predicted_velocity) {}
  bool reads_predicted_velocity() const { return predicted_velocity_; }

  // Π_ij for one pair. Approaching pairs only: μ = 0 (and so Π = 0) when v_ij·x_ij ≥ 0, written
  // without a branch, which neighbour rows would mispredict half the time. With
  // d = r² + 0.01 h² and μ = h v·x / d: Π = h v·x (−α c̄ d + β h v·x) / (d² ρ̄), one division.
  double pi(const Vec2& xij, const Vec2& vij, double c_mean, double rho_mean, double h) const {
    return pi(alpha_, beta_, xij, vij, c_mean, rho_mean, h);
  }
  static double pi(double alpha, double beta, const Vec2& xij, const Vec2& vij, double c_mean,
                   double rho_mean, double h) {
    const double vx = std::min(vij.dot(xij), 0.0);
    const double d = xij.squaredNorm() + 0.01 * h * h;
    return h * vx * (-alpha * c_mean * d + beta * h * vx) / (d * d * rho_mean);
  }

  class Row {
   public:
    Row(StepContext& ctx, const ArtificialViscosity& av, std::size_t i)
        : p_(ctx.particles),
          velocity_(av.predicted_velocity_ ? *ctx.predicted_velocity : p_.velocity),
          dummy_velocity_(av.predicted_velocity_ ? *ctx.boundary_pair_predicted_velocity
                                                 : ctx.boundary_pair_velocity),
          alpha_(av.alpha_),
          beta_(av.beta_),
          h_(ctx.kernel.smoothing_length()),
          i_(i),
          vi_(velocity_[i]),
          ci_(p_.sound_speed[i]),
          rhoi_(p_.density[i]) {}
    void inner(int j, std::size_t, const Vec2& xij, const Vec2& grad) {
      const double c = 0.5 * (ci_ + p_.sound_speed[j]);
      const double rho = 0.5 * (rhoi_ + p_.density[j]);
      add(p_.mass[j] * pi(alpha_, beta_, xij, vi_ - velocity_[j], c, rho, h_), grad);
    }
    // Returns the dummy's share of a_i (pair_pass.hpp: the dummy's owner takes it back).
    Vec2 boundary(int, std::size_t k, const Vec2& xij, const Vec2& grad) {
      return add(p_.mass[i_] * pi(alpha_, beta_, xij, vi_ - dummy_velocity_[k], ci_, rhoi_, h_),
                 grad);
    }
    void finish() { p_.acceleration[i_] += Vec2(ax_, ay_); }

   private:
    Vec2 add(double scale, const Vec2& grad) {
      const double x = scale * grad.x(), y = scale * grad.y();
      ax_ -= x;
      ay_ -= y;
      return {-x, -y};
    }
    ParticleSet& p_;
    const std::vector<Vec2>& velocity_;
    const std::vector<Vec2>& dummy_velocity_;
    double alpha_, beta_, h_;
    std::size_t i_;
    Vec2 vi_;
    double ci_, rhoi_;
    double ax_ = 0.0, ay_ = 0.0;
  };

  Row row(StepContext& ctx, std::size_t i) const { return Row(ctx, *this, i); }

  // Its timer name, and whether its finish() sets the field or adds to it (effect.hpp, Write).
  static constexpr std::string_view kName = "artificial_viscosity";
  static constexpr Write kWrites = Write::Adds;

 private:
  double alpha_;
  double beta_;
  bool predicted_velocity_;
};

// The term with the scene's [artificial_viscosity] coefficients.
ArtificialViscosity artificial_viscosity(const Scene& scene);

}  // namespace sphwall
