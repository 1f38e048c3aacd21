// Dynamic relaxation: dv/dt −= ζ v while t < t_until, so that a quasi-static state (e.g. a
// soil column settling under gravity) is reached without long elastic ringing
// (docs/method.md §15).
#pragma once

#include "model/effect.hpp"

namespace sphwall {

class VelocityDamping final : public Effect {
 public:
  VelocityDamping(double rate, double until) : rate_(rate), until_(until) {}
  std::string_view name() const override { return "velocity_damping"; }
  Capabilities capabilities() const override { return {.phases = {Phase::Forces}}; }
  void forces(StepContext& ctx) override;
  double rate() const { return rate_; }
  double until() const { return until_; }

 private:
  double rate_;
  double until_;
};

}  // namespace sphwall
