// Strain rate and spin, docs/method.md §4:
//   ε̇_i^{αβ} = ½ Σ_j (m_j/ρ_j) [(v_j^α − v_i^α) ∂_β W_ij + (v_j^β − v_i^β) ∂_α W_ij]
//   ω̇_i^{αβ} = ½ Σ_j (m_j/ρ_j) [(v_j^α − v_i^α) ∂_β W_ij − (v_j^β − v_i^β) ∂_α W_ij]
// from the velocity gradient L_αβ = Σ_j (m_j/ρ_j)(v_j − v_i)^α ∂_β W_ij; a dummy partner
// mirrors m and ρ of i. A term of the rates pass (pair_pass.hpp).
#pragma once

#include <vector>

#include "model/effect.hpp"

namespace sphwall {

class StrainRate {
 public:
  // L accumulated entry by entry in scalars (Eigen's 2×2 outer-product update would store it
  // to memory every pair when vectorised).
  class Row {
   public:
    Row(StepContext& ctx, const std::vector<double>& volume, std::size_t i)
        : p_(ctx.particles),
          dummy_velocity_(ctx.boundary_pair_velocity),
          volume_(volume),
          i_(i),
          vi_(p_.velocity[i]) {}
    void inner(int j, std::size_t, const Vec2&, const Vec2& grad) {
      add(volume_[j], p_.velocity[j], grad);
    }
    void boundary(int, std::size_t k, const Vec2&, const Vec2& grad) {
      add(volume_[i_], dummy_velocity_[k], grad);
    }
    void finish() {
      Mat2 rate;
      rate << lxx_, 0.5 * (lxy_ + lyx_), 0.5 * (lxy_ + lyx_), lyy_;
      p_.strain_rate[i_] = rate;  // sets them (kWrites)
      p_.spin[i_] = 0.5 * (lxy_ - lyx_);
    }

   private:
    void add(double volume, const Vec2& vj, const Vec2& grad) {
      const double dvx = volume * (vj.x() - vi_.x()), dvy = volume * (vj.y() - vi_.y());
      lxx_ += dvx * grad.x();
      lxy_ += dvx * grad.y();
      lyx_ += dvy * grad.x();
      lyy_ += dvy * grad.y();
    }
    ParticleSet& p_;
    const std::vector<Vec2>& dummy_velocity_;
    const std::vector<double>& volume_;
    std::size_t i_;
    Vec2 vi_;
    double lxx_ = 0.0, lxy_ = 0.0, lyx_ = 0.0, lyy_ = 0.0;
  };

  // m_i/ρ_i once per particle rather than once per pair (pair_pass.hpp: the prepare functions).
  void begin_prepare(StepContext& ctx) { volume_.resize(ctx.particles.soil_count()); }
  void prepare_particles(StepContext& ctx, std::size_t begin, std::size_t end) {
    const ParticleSet& p = ctx.particles;
    for (std::size_t i = begin; i < end; ++i) volume_[i] = p.mass[i] / p.density[i];
  }
  Row row(StepContext& ctx, std::size_t i) const { return Row(ctx, volume_, i); }

  // Its timer name, and whether its finish() sets the field or adds to it (effect.hpp, Write).
  static constexpr std::string_view kName = "strain_rate";
  static constexpr Write kWrites = Write::Sets;

 private:
  std::vector<double> volume_;  // m_i/ρ_i, scratch of one pass
};

}  // namespace sphwall
