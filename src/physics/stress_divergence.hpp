// Momentum equation, stress part (paper eq. 8):
//   dv_i/dt += Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²)·∇_i W_ij
// with the in-plane block of the plane-strain stress. Dummy partners carry m_B = m_i,
// ρ_B = ρ_i and σ_B from dummy_stress() (Bui et al. 2008; physics.md §5).
#pragma once

#include "physics/effect.hpp"

namespace sphwall {

class StressDivergence final : public Effect {
 public:
  std::string_view name() const override { return "stress_divergence"; }
  bool uses(Phase p) const override { return p == Phase::Forces; }
  void add_forces(StepContext& ctx) override;

 private:
  std::vector<Mat2> stress_over_density2_;  // σ_i/ρ_i², scratch of one call
};

}  // namespace sphwall
