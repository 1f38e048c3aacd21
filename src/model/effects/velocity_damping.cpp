#include "model/effects/velocity_damping.hpp"

#include <limits>

#include "core/parallel.hpp"
#include "model/component.hpp"

namespace sphwall {

void VelocityDamping::forces(StepContext& ctx) {
  if (ctx.time >= until_) return;
  ParticleSet& p = ctx.particles;
  for_each_particle_light(p.soil_count(),
                          [&](std::size_t i) { p.acceleration[i] -= rate_ * p.velocity[i]; });
}

namespace {

void declare(Declarations& d) {
  d.real("coefficient", "1/s", "20.0", {0.0, 1e6, true},
         "damping rate ζ of the settling force −ζv");
  d.real("until", "s", "1.0e9", {0.0},
         "damping acts while t < until (past time.end: the whole run)");
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Section s = ctx.scene.section("velocity_damping");
  return one_effect(std::make_unique<VelocityDamping>(s.real("coefficient"), s.real("until")),
                    reason);
}

}  // namespace

EffectComponent velocity_damping_component() {
  return {.name = "velocity_damping",
          .meaning = "viscous damping −ζv for quasi-static settling (docs/method.md §15)",
          .table = "velocity_damping",
          .declare = declare,
          .build = build};
}

}  // namespace sphwall
