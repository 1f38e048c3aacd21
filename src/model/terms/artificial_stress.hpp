// Artificial stress against the tensile instability (Gray, Monaghan & Swift 2001; paper eqs.
// 10–16, docs/method.md §6):
//   dv_i/dt += Σ_j m_j (R_i + R_j) f_ij^n · ∇_i W_ij,   f_ij = W(r_ij, h) / W(Δd, h),
// where R_i is built in the principal frame of σ_i: R'_a = −ε σ'_a / ρ_i² for each tensile
// principal stress σ'_a > 0, else 0, then rotated back. A term of the soil's forces pass
// (pair_pass.hpp, soil_pair_passes.cpp), summed in the same loop over the neighbours as the
// stress divergence; only built when a scene lists it or carries cohesion.
// A pair adds m_j f^n (R_i + R_j)·∇W only when R_i or R_j is non-zero: in a soil mostly in
// compression most pairs add an exact zero, and the row skips them (and their f^n) without
// changing a bit of the sum; a particle whose principal stresses are both clearly compressive
// skips the principal frame too (its R is zero whatever the rounding of the frame). f^n comes
// from a table over the kernel value (kernel_power_table.hpp, within 1e-14 of the largest f^n).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/component.hpp"
#include "model/effect.hpp"
#include "model/effects/dummy_boundary.hpp"
#include "model/terms/kernel_power_table.hpp"

namespace sphwall {

class ArtificialStress {
 public:
  ArtificialStress(double epsilon, double exponent, double reference_kernel_value)
      : epsilon_(epsilon),
        exponent_(exponent),
        reference_(reference_kernel_value),
        inverse_reference_(1.0 / reference_kernel_value) {}

  class Row {
   public:
    Row(StepContext& ctx, const ArtificialStress& as, std::size_t i)
        : p_(ctx.particles),
          values_(ctx.neighbours.inner),
          boundary_values_(ctx.neighbours.boundary),
          as_(as),
          i_(i),
          tensile_i_(as.tensile_[i] != 0),
          ri_(as.r_[i]) {}
    void inner(int j, std::size_t k, const Vec2&, const Vec2& grad) {
      if (!as_.any_tensile_ || (!tensile_i_ && as_.tensile_[j] == 0)) return;
      add(p_.mass[j] * as_.power_(values_.value(k)), ri_ + as_.r_[j], grad);
    }
    // Returns the dummy's share of a_i (pair_pass.hpp: the dummy's owner takes it back). A
    // dummy's R is that of its soil particle reflected (dummy_stress): zero with R_i.
    Vec2 boundary(int j, std::size_t k, const Vec2&, const Vec2& grad) {
      if (!tensile_i_) return Vec2::Zero();
      const std::size_t b = static_cast<std::size_t>(j) - p_.soil_count();
      const Mat2 rb = dummy_stress(ri_, p_.boundary_reflection[b], p_.boundary_slip[b]);
      return add(p_.mass[i_] * as_.power_(boundary_values_.value(k)), ri_ + rb, grad);
    }
    void finish() {
      if (as_.any_tensile_) p_.acceleration[i_] += Vec2(ax_, ay_);
    }

   private:
    Vec2 add(double scale, const Mat2& r, const Vec2& grad) {
      const double x = scale * (r(0, 0) * grad.x() + r(0, 1) * grad.y());
      const double y = scale * (r(1, 0) * grad.x() + r(1, 1) * grad.y());
      ax_ += x;
      ay_ += y;
      return {x, y};
    }
    ParticleSet& p_;
    const NeighbourRows& values_;
    const NeighbourRows& boundary_values_;
    const ArtificialStress& as_;
    std::size_t i_;
    bool tensile_i_;
    Mat2 ri_;
    double ax_ = 0.0, ay_ = 0.0;
  };

  // R_i and whether it is non-zero for every soil particle (pair_pass.hpp: the prepare
  // functions); the table of f^n is built at the first call, W(0) from the step's kernel.
  void begin_prepare(StepContext& ctx);
  void prepare_particles(StepContext& ctx, std::size_t begin, std::size_t end);
  void end_prepare(StepContext& ctx);
  Row row(StepContext& ctx, std::size_t i) const { return Row(ctx, *this, i); }

  // Its timer name, whether it adds to the field, and that it reads W_ij (pair_pass.hpp).
  static constexpr std::string_view kName = "artificial_stress";
  static constexpr Write kWrites = Write::Adds;
  static constexpr bool kReadsKernelValues = true;

  // The term as the reference that tests hold it to: R from the principal frame for every
  // particle, every pair summed (zero terms included) and f^n from std::pow.
  ArtificialStress over_every_pair() const {
    ArtificialStress reference = *this;
    reference.every_pair_ = true;
    return reference;
  }

  // R_i for one stress state (exposed for tests), paper eqs. 12–16.
  Mat2 artificial_stress(const Mat2& sigma, double density) const;
  // Particles with a non-zero R in the last prepare (exposed for tests and measurement).
  std::size_t tensile_count() const;

 private:
  double epsilon_;
  double exponent_;
  double reference_;          // W(Δd, h)
  double inverse_reference_;  // 1 / W(Δd, h)
  KernelPowerTable power_;    // f^n from W

  std::vector<Mat2> r_;
  std::vector<unsigned char> tensile_;  // R_i ≠ 0
  bool any_tensile_ = false;
  bool every_pair_ = false;  // the reference (over_every_pair)
};

// Why the scene calls for the artificial stress (listed, or implied by cohesion; with a
// strength-reduction trial's ε), or nothing: the soil's forces pass adds the term then.
std::optional<std::string> artificial_stress_reason(const Scene& scene);
// The term with the scene's [artificial_stress] values (ε of a trial in a strength-reduction
// trial).
ArtificialStress artificial_stress_term(const Scene& scene);

EffectComponent artificial_stress_component();

}  // namespace sphwall
