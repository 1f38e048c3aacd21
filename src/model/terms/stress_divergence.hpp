// Momentum equation, stress part (paper eq. 8):
//   dv_i/dt += Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²)·∇_i W_ij
// with the in-plane block of the plane-strain stress. Dummy partners carry m_B = m_i,
// ρ_B = ρ_i and σ_B from dummy_stress() (Bui et al. 2008; docs/method.md §10). A term of the forces
// pass (pair_pass.hpp).
#pragma once

#include <vector>

#include "model/effect.hpp"
#include "model/effects/dummy_boundary.hpp"

namespace sphwall {

class StressDivergence {
 public:
  // a_i += m_j (S_i + S_j)·∇W_ij, S = σ/ρ², accumulated in scalars.
  class Row {
   public:
    Row(StepContext& ctx, const std::vector<Mat2>& s, std::size_t i)
        : p_(ctx.particles), s_(s), i_(i), si_(s[i]) {}
    void inner(int j, std::size_t, const Vec2&, const Vec2& grad) { add(p_.mass[j], s_[j], grad); }
    // Returns the dummy's share of a_i (pair_pass.hpp: the dummy's owner takes it back).
    Vec2 boundary(int j, std::size_t, const Vec2&, const Vec2& grad) {
      const std::size_t b = static_cast<std::size_t>(j) - p_.soil_count();
      return add(p_.mass[i_], dummy_stress(si_, p_.boundary_reflection[b], p_.boundary_slip[b]),
                 grad);
    }
    void finish() { p_.acceleration[i_] = Vec2(ax_, ay_); }  // sets it (kWrites)

   private:
    Vec2 add(double mass, const Mat2& sj, const Vec2& grad) {
      const double x =
          mass * ((si_(0, 0) + sj(0, 0)) * grad.x() + (si_(0, 1) + sj(0, 1)) * grad.y());
      const double y =
          mass * ((si_(1, 0) + sj(1, 0)) * grad.x() + (si_(1, 1) + sj(1, 1)) * grad.y());
      ax_ += x;
      ay_ += y;
      return {x, y};
    }
    ParticleSet& p_;
    const std::vector<Mat2>& s_;
    std::size_t i_;
    Mat2 si_;
    double ax_ = 0.0, ay_ = 0.0;
  };

  // σ/ρ² once per particle rather than once per pair (pair_pass.hpp: the prepare functions).
  void begin_prepare(StepContext& ctx) { stress_over_density2_.resize(ctx.particles.soil_count()); }
  void prepare_particles(StepContext& ctx, std::size_t begin, std::size_t end) {
    const ParticleSet& p = ctx.particles;
    for (std::size_t i = begin; i < end; ++i) {
      stress_over_density2_[i] = p.stress[i].plane / (p.density[i] * p.density[i]);
    }
  }
  Row row(StepContext& ctx, std::size_t i) const { return Row(ctx, stress_over_density2_, i); }

  // Its timer name, and whether its finish() sets the field or adds to it (effect.hpp, Write).
  static constexpr std::string_view kName = "stress_divergence";
  static constexpr Write kWrites = Write::Sets;

 private:
  std::vector<Mat2> stress_over_density2_;  // σ_i/ρ_i², scratch of one pass
};

}  // namespace sphwall
