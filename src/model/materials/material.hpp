// A constitutive model is a pure stress update: given the stress, the strain rate and spin of a
// particle and the time step, it returns the new stress and updates the particle's own state.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "core/types.hpp"

namespace sphwall {

// How a material advances σ over a step with the step's ε̇ and ω held (docs/method.md §7a):
// the elastic trial and the backward-Euler return (the default), forward Euler of the
// continuum's elastic–plastic rate and then the return (Bui et al. 2008, the scheme before
// step 19), or the explicit midpoint rule of that rate. Measured in the performance account's time-step
// section.
enum class StressIntegration { ForwardEuler, Midpoint, BackwardEulerReturn, MidpointReturn };

// time.stress_integration's names, the default first; the scene's choices are these.
inline constexpr std::array<std::pair<std::string_view, StressIntegration>, 4>
    kStressIntegrationNames{{{"return_mapping", StressIntegration::BackwardEulerReturn},
                             {"forward_euler", StressIntegration::ForwardEuler},
                             {"midpoint", StressIntegration::Midpoint},
                             {"midpoint_return", StressIntegration::MidpointReturn}}};

// The integration of one of those names (the scene's loader has checked it is one).
inline StressIntegration stress_integration_named(std::string_view name) {
  for (const auto& [text, integration] : kStressIntegrationNames) {
    if (text == name) return integration;
  }
  return kStressIntegrationNames.front().second;
}

class Material {
 public:
  virtual ~Material() = default;
  virtual std::string_view model() const = 0;
  virtual double density() const = 0;
  // Fastest elastic wave speed, which limits the explicit time step (docs/method.md §17).
  virtual double wave_speed() const = 0;
  // σ ← σ + Δt σ̇(ε̇, ω̇) followed by any return to the admissible set, σ̇ taken where the
  // stress integration says (stress_integration()).
  virtual Stress update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                        MaterialState& state) const = 0;
  // Strength reduction (docs/method.md §24): from now on the strength of the scene's
  // parameters divided by `factor` (c/F, tan φ/F), F = 1 the scene's own. False, and nothing
  // changed, for a model without a strength.
  virtual bool reduce_strength(double /*factor*/) { return false; }

  void set_stress_integration(StressIntegration integration) { integration_ = integration; }
  StressIntegration stress_integration() const { return integration_; }

 private:
  StressIntegration integration_ = StressIntegration::BackwardEulerReturn;
};

// Elastic constants shared by the models.
struct ElasticModuli {
  double youngs_modulus;
  double poisson_ratio;
  double shear() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double bulk() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  double p_wave() const { return bulk() + 4.0 * shear() / 3.0; }  // constrained modulus
};

// The four independent components of a symmetric plane-strain stress (or of a rate or
// deviator of one) as scalars: the materials' updates run once per particle and step, and
// Eigen's 2×2 temporaries would make round trips through memory between their steps.
struct StressComponents {
  double xx, yy, xy, zz;
  double trace() const { return xx + yy + zz; }  // I1
};

inline StressComponents components(const Stress& s) {
  return {s.plane(0, 0), s.plane(1, 1), s.plane(0, 1), s.zz};
}

inline Stress to_stress(const StressComponents& c) {
  Stress s;
  s.plane << c.xx, c.xy, c.xy, c.yy;
  s.zz = c.zz;
  return s;
}

}  // namespace sphwall
