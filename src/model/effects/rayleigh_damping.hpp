// A dynamic stage's material damping (docs/method.md §15b): the mass-proportional term of
// Rayleigh damping, C = α_R M, on the soil while from ≤ t < until,
//   dv/dt −= α_R v,   α_R = 2 ξ ω_f,   ω_f = 2π f,                              (15b.1)
// so the damping ratio is ξ at the frequency f and ξ(ω) = ξ ω_f / ω at others. In a shaken
// scene v is the velocity relative to the moving ground (§28a), as Rayleigh's damping is.
#pragma once

#include "model/effect.hpp"

namespace sphwall {

struct RayleighDampingSpec {
  double damping_ratio = 0.0;  // ξ at f
  double frequency = 0.0;      // f, Hz
  double from = 0.0, until = 0.0;
  double rate() const;         // α_R, 1/s (eq. 15b.1)
};

class RayleighDamping final : public Effect {
 public:
  explicit RayleighDamping(RayleighDampingSpec spec) : spec_(spec), rate_(spec.rate()) {}
  std::string_view name() const override { return "rayleigh_damping"; }
  Capabilities capabilities() const override { return {.phases = {Phase::Forces}}; }
  void forces(StepContext& ctx) override;
  const RayleighDampingSpec& spec() const { return spec_; }

 private:
  RayleighDampingSpec spec_;
  double rate_;
};

}  // namespace sphwall
