// Continuity equation, paper eq. 8: dρ_i/dt = Σ_j m_j (v_i − v_j)·∇_i W_ij. Dummy partners
// mirror the soil particle's mass (docs/method.md §10). A term of the rates pass (pair_pass.hpp).
#pragma once

#include "model/effect.hpp"

namespace sphwall {

class Continuity {
 public:
  class Row {
   public:
    Row(StepContext& ctx, std::size_t i)
        : p_(ctx.particles),
          dummy_velocity_(ctx.boundary_pair_velocity),
          i_(i),
          vi_(p_.velocity[i]) {}
    void inner(int j, std::size_t, const Vec2&, const Vec2& grad) {
      rate_ += p_.mass[j] * (vi_ - p_.velocity[j]).dot(grad);
    }
    void boundary(int, std::size_t k, const Vec2&, const Vec2& grad) {
      rate_ += p_.mass[i_] * (vi_ - dummy_velocity_[k]).dot(grad);
    }
    void finish() { p_.density_rate[i_] = rate_; }  // sets it (kWrites)

   private:
    ParticleSet& p_;
    const std::vector<Vec2>& dummy_velocity_;
    std::size_t i_;
    Vec2 vi_;
    double rate_ = 0.0;
  };

  Row row(StepContext& ctx, std::size_t i) const { return Row(ctx, i); }
  // Its timer name, and whether its finish() sets the field or adds to it (effect.hpp, Write).
  static constexpr std::string_view kName = "continuity";
  static constexpr Write kWrites = Write::Sets;
};

}  // namespace sphwall
