#include "model/effects/rayleigh_damping.hpp"

#include <numbers>

#include "core/parallel.hpp"
#include "model/component.hpp"

namespace sphwall {

double RayleighDampingSpec::rate() const {
  return 2.0 * damping_ratio * 2.0 * std::numbers::pi * frequency;  // eq. 15b.1
}

void RayleighDamping::forces(StepContext& ctx) {
  if (ctx.time < spec_.from || ctx.time >= spec_.until) return;
  ParticleSet& p = ctx.particles;
  for_each_particle_light(p.soil_count(),
                          [&](std::size_t i) { p.acceleration[i] -= rate_ * p.velocity[i]; });
}

namespace {

void declare(Declarations& d) {
  d.real("damping_ratio", "-", "0.05", {0.0, 1.0},
         "ξ, the soil's damping ratio at the frequency f (2-5 % for soil at small strain)");
  d.real("frequency", "Hz", "2.5", {0.0, 1e4, true},
         "f where the ratio is ξ: near the model's fundamental frequency V_s/(4H)");
  d.real("from", "s", "0.0", {0.0}, "the dynamic stage begins at this time");
  d.real("until", "s", "1.0e9", {0.0}, "it ends at this time (past time.end: the whole run)");
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Section s = ctx.scene.section("rayleigh_damping");
  const RayleighDampingSpec spec{s.real("damping_ratio"), s.real("frequency"), s.real("from"),
                                 s.real("until")};
  return one_effect(std::make_unique<RayleighDamping>(spec), reason);
}

}  // namespace

EffectComponent rayleigh_damping_component() {
  return {.name = "rayleigh_damping",
          .meaning = "a dynamic stage's material damping: Rayleigh's mass-proportional term "
                     "(docs/method.md §15b)",
          .table = "rayleigh_damping",
          .declare = declare,
          .build = build};
}

}  // namespace sphwall
