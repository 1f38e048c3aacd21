// Strain rate and spin, physics.md §3:
//   ε̇_i^{αβ} = ½ Σ_j (m_j/ρ_j) [(v_j^α − v_i^α) ∂_β W_ij + (v_j^β − v_i^β) ∂_α W_ij]
//   ω̇_i^{αβ} = ½ Σ_j (m_j/ρ_j) [(v_j^α − v_i^α) ∂_β W_ij − (v_j^β − v_i^β) ∂_α W_ij]
#pragma once

#include "physics/effect.hpp"

namespace sphwall {

class StrainRate final : public Effect {
 public:
  std::string_view name() const override { return "strain_rate"; }
  bool uses(Phase p) const override { return p == Phase::Rates; }
  void add_rates(StepContext& ctx) override;

 private:
  std::vector<double> volume_;  // m_i/ρ_i, scratch of one call
};

}  // namespace sphwall
