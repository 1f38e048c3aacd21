// Monaghan artificial viscosity, paper eq. 9:
//   dv_i/dt −= Σ_j m_j Π_ij ∇_i W_ij,
//   Π_ij = (−α c̄_ij μ_ij + β μ_ij²) / ρ̄_ij  when v_ij·x_ij < 0, else 0,
//   μ_ij = h v_ij·x_ij / (r² + 0.01 h²).
#pragma once

#include "physics/effect.hpp"

namespace sphwall {

class ArtificialViscosity final : public Effect {
 public:
  ArtificialViscosity(double alpha, double beta) : alpha_(alpha), beta_(beta) {}
  std::string_view name() const override { return "artificial_viscosity"; }
  bool uses(Phase p) const override { return p == Phase::Forces; }
  void add_forces(StepContext& ctx) override;

  // Π_ij for one pair (exposed for tests).
  double pi(const Vec2& xij, const Vec2& vij, double c_mean, double rho_mean, double h) const;

 private:
  // Π_ij = numerator / denominator (see pi()); the loop divides a batch of pairs at once.
  struct Fraction {
    double numerator;
    double denominator;
  };
  Fraction pi_fraction(const Vec2& xij, const Vec2& vij, double c_mean, double rho_mean,
                       double h) const;

  double alpha_;
  double beta_;
};

}  // namespace sphwall
