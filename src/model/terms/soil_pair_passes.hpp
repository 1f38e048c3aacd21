// The soil's pair sums (docs/method.md §3–5): the rates pass (continuity and strain rate) and
// the forces pass (stress divergence, with the artificial viscosity when the scene lists it and
// the artificial stress when it lists it or has cohesion),
// each one loop over the neighbour rows (pair_pass.hpp). With sph.fused_pair_passes = false
// every term is a pass and a timer of its own (slower; for timing the terms one by one).
#pragma once

#include "model/component.hpp"

namespace sphwall {

EffectComponent soil_pair_passes_component();

// Whether the scene sums the pair terms of a phase in one pass (sph.fused_pair_passes).
bool fused_pair_passes(const Scene& scene);

}  // namespace sphwall
