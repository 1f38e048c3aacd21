// Continuity equation, paper eq. 8: dρ_i/dt = Σ_j m_j (v_i − v_j)·∇_i W_ij.
#pragma once

#include "physics/effect.hpp"

namespace sphwall {

class Continuity final : public Effect {
 public:
  std::string_view name() const override { return "continuity"; }
  bool uses(Phase p) const override { return p == Phase::Rates; }
  void add_rates(StepContext& ctx) override;
};

}  // namespace sphwall
