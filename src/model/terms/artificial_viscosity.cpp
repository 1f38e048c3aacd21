#include "model/terms/artificial_viscosity.hpp"

#include "model/component.hpp"
#include "model/terms/pair_pass.hpp"
#include "model/terms/soil_pair_passes.hpp"

namespace sphwall {

ArtificialViscosity artificial_viscosity(const Scene& scene) {
  const Section s = scene.section("artificial_viscosity");
  return {s.real("alpha"), s.real("beta"), s.text("velocity") == "predicted"};
}

namespace {

void declare(Declarations& d) {
  d.real("alpha", "-", "0.1", {0.0, 10.0}, "linear coefficient α of Monaghan's viscosity");
  d.real("beta", "-", "0.0", {0.0, 10.0}, "quadratic coefficient β of Monaghan's viscosity");
  d.add("velocity", ParamType::Choice, "-", "\"predicted\"",
        "the velocities v_ij is taken from: predicted to the force's time, v + ½Δt a (second "
        "order in dt), or the half step's (first order; docs/method.md §16)")
      .choices = {"predicted", "half_step"};
}

// Listed, the viscosity is a term of the soil's forces pass (soil_pair_passes.cpp); only with
// the passes unfused is it a pass of its own.
std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  if (fused_pair_passes(ctx.scene)) return {};
  return one_effect(std::make_unique<PairPass<ArtificialViscosity>>(
                        Phase::Forces, false, artificial_viscosity(ctx.scene)),
                    reason);
}

}  // namespace

EffectComponent artificial_viscosity_component() {
  return {.name = "artificial_viscosity",
          .meaning = "Monaghan artificial viscosity Π_ij (paper eq. 9, docs/method.md §5)",
          .table = "artificial_viscosity", .declare = declare, .build = build};
}

}  // namespace sphwall
