#include "physics/effect_registry.hpp"

#include <stdexcept>

#include "core/kernel.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/dummy_boundary.hpp"
#include "physics/gravity.hpp"
#include "physics/strain_rate.hpp"
#include "physics/stress_divergence.hpp"
#include "physics/velocity_damping.hpp"

namespace sphwall {

namespace {

std::unique_ptr<Effect> make_selectable(const std::string& name, const Scene& scene) {
  if (name == "gravity") return std::make_unique<Gravity>(scene.gravity);
  if (name == "artificial_viscosity") {
    return std::make_unique<ArtificialViscosity>(scene.viscosity_alpha, scene.viscosity_beta);
  }
  if (name == "artificial_stress") {
    const auto kernel = make_kernel(scene.kernel, scene.smoothing_length());
    return std::make_unique<ArtificialStress>(scene.artificial_stress_epsilon,
                                              scene.artificial_stress_exponent,
                                              kernel->value(scene.dx));
  }
  if (name == "velocity_damping") {
    return std::make_unique<VelocityDamping>(scene.damping_coefficient, scene.damping_until);
  }
  throw std::invalid_argument("no effect named '" + name + "'");
}

}  // namespace

std::vector<ActiveEffect> build_effects(const Scene& scene, const ParticleSet&) {
  std::vector<ActiveEffect> out;
  if (!scene.boundaries.empty()) {
    out.push_back({std::make_unique<DummyBoundary>(scene.beta_max),
                   "implied by [boundaries]"});
  }
  out.push_back({std::make_unique<Continuity>(), "core"});
  out.push_back({std::make_unique<StrainRate>(), "core"});
  out.push_back({std::make_unique<StressDivergence>(), "core"});
  for (const auto& name : scene.effects) {
    out.push_back({make_selectable(name, scene), "listed in effects"});
  }
  // Cohesion lets the soil carry tension, which needs the artificial stress (physics.md §2).
  bool cohesive = false;
  for (const auto& m : scene.materials) cohesive = cohesive || m.cohesion > 0.0;
  if (cohesive && scene.artificial_stress_implied_by_cohesion &&
      !scene.has_effect("artificial_stress")) {
    out.push_back({make_selectable("artificial_stress", scene), "implied by cohesion > 0"});
  }
  return out;
}

}  // namespace sphwall
