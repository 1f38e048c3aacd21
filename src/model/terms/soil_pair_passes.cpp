#include "model/terms/soil_pair_passes.hpp"

#include "model/terms/artificial_stress.hpp"
#include "model/terms/artificial_viscosity.hpp"
#include "model/terms/continuity.hpp"
#include "model/terms/pair_pass.hpp"
#include "model/terms/strain_rate.hpp"
#include "model/terms/stress_divergence.hpp"

namespace sphwall {

namespace {

template <class... Terms>
ActiveEffect pass(Phase phase, bool runs_stress_update, const std::string& reason, Terms... terms) {
  return activate(std::make_unique<PairPass<Terms...>>(phase, runs_stress_update, terms...),
                  reason);
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Scene& scene = ctx.scene;
  std::vector<ActiveEffect> out;
  if (!fused_pair_passes(scene)) {
    out.push_back(pass(Phase::Rates, false, reason, Continuity{}));
    out.push_back(pass(Phase::Rates, false, reason, StrainRate{}));
    out.push_back(pass(Phase::Forces, false, reason, StressDivergence{}));
    return out;  // the viscosity and artificial stress are passes of their own then
  }
  out.push_back(pass(Phase::Rates, true, reason, Continuity{}, StrainRate{}));
  // The forces pass: the stress divergence, and the viscosity and artificial stress when the
  // scene calls for them, each named with its reason after the pass's own.
  const bool viscous = scene.has_effect("artificial_viscosity");
  const std::optional<std::string> tensile = artificial_stress_reason(scene);
  std::string forces_reason = reason;
  if (viscous) forces_reason += "; artificial_viscosity listed in effects";
  if (tensile) forces_reason += "; artificial_stress " + *tensile;
  if (viscous && tensile) {
    out.push_back(pass(Phase::Forces, false, forces_reason, StressDivergence{},
                       artificial_viscosity(scene), artificial_stress_term(scene)));
  } else if (viscous) {
    out.push_back(
        pass(Phase::Forces, false, forces_reason, StressDivergence{}, artificial_viscosity(scene)));
  } else if (tensile) {
    out.push_back(pass(Phase::Forces, false, forces_reason, StressDivergence{},
                       artificial_stress_term(scene)));
  } else {
    out.push_back(pass(Phase::Forces, false, forces_reason, StressDivergence{}));
  }
  return out;
}

void declare(Declarations& d) {
  d.flag("fused_pair_passes", true,
         "sum the pair terms of a phase in one pass over the neighbours (false: one pass and one "
         "timer per effect, slower)");
}

}  // namespace

bool fused_pair_passes(const Scene& scene) {
  return scene.section("sph").boolean("fused_pair_passes");
}

EffectComponent soil_pair_passes_component() {
  return {.name = "soil_pair_passes",
          .meaning =
              "continuity, strain rate and stress divergence of the soil (docs/method.md "
              "§3, §4)",
          .listable = false,
          .placement = Placement::First,
          .table = "sph",
          .declare = declare,
          .implied = [](const Scene&) -> std::optional<std::string> { return "core"; },
          .build = build};
}

}  // namespace sphwall
