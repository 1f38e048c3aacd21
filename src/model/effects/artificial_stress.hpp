// Artificial stress against the tensile instability (Gray, Monaghan & Swift 2001; paper eqs.
// 10–16, docs/method.md §6):
//   dv_i/dt += Σ_j m_j (R_i + R_j) f_ij^n · ∇_i W_ij,   f_ij = W(r_ij, h) / W(Δd, h),
// where R_i is built in the principal frame of σ_i: R'_a = −ε σ'_a / ρ_i² for each tensile
// principal stress σ'_a > 0, else 0, then rotated back. Only constructed when a scene lists it
// or carries cohesion; its per-particle R lives here and nowhere else.
// A pair adds m_j f^n (R_i + R_j)·∇W only when R_i or R_j is non-zero: in a soil mostly in
// compression most pairs add an exact zero, and forces() skips them (and their f^n) without
// changing a bit of the sum; a particle whose principal stresses are both clearly compressive
// skips the principal frame too (its R is zero whatever the rounding of the frame). f^n comes
// from a table over the kernel value (kernel_power_table.hpp, within 1e-14 of the largest f^n).
#pragma once

#include <vector>

#include "model/effect.hpp"
#include "model/effects/kernel_power_table.hpp"

namespace sphwall {

class ArtificialStress final : public Effect {
 public:
  ArtificialStress(double epsilon, double exponent, double reference_kernel_value)
      : epsilon_(epsilon),
        exponent_(exponent),
        reference_(reference_kernel_value),
        inverse_reference_(1.0 / reference_kernel_value) {}
  std::string_view name() const override { return "artificial_stress"; }
  // f_ij = (W_ij / W(Δd))ⁿ reads the kernel values.
  Capabilities capabilities() const override {
    return {
        .phases = {Phase::Forces}, .reads_kernel_values = true, .writes_dummy_pair_forces = true};
  }
  void forces(StepContext& ctx) override;
  // The same sum over every pair, zero terms included, with std::pow for f^n: the reference
  // that tests hold forces() to.
  void forces_over_every_pair(StepContext& ctx);

  // R_i for one stress state (exposed for tests), paper eqs. 12–16.
  Mat2 artificial_stress(const Mat2& sigma, double density) const;
  // Particles with a non-zero R in the last forces() call (exposed for tests and measurement).
  std::size_t tensile_count() const;

 private:
  double epsilon_;
  double exponent_;
  double reference_;          // W(Δd, h)
  double inverse_reference_;  // 1 / W(Δd, h)
  KernelPowerTable power_;    // f^n from W, built at the first forces() (W(0) from its kernel)
  // R_i and whether it is non-zero, for every soil particle; returns whether any is.
  bool prepare(const ParticleSet& p);

  std::vector<Mat2> r_;
  std::vector<unsigned char> tensile_;  // R_i ≠ 0
};

}  // namespace sphwall
