// The soil's pair sums (docs/method.md §3–5): the rates pass (continuity and strain rate) and
// the forces pass (stress divergence, with the artificial viscosity when the scene lists it and
// the artificial stress when it lists it or has cohesion),
// each one loop over the neighbour rows (pair_pass.hpp). With sph.fused_pair_passes = false
// every term is a pass and a timer of its own (slower; for timing the terms one by one).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "model/component.hpp"

namespace sphwall {

EffectComponent soil_pair_passes_component();

// Whether the scene sums the pair terms of a phase in one pass (sph.fused_pair_passes).
bool fused_pair_passes(const Scene& scene);

// A fused pass's reason names each later term's after its own: "core; TERM REASON; TERM REASON".
// The reason of `term` in the pass named `pass_name` ("a+b+c") with `pass_reason`, as the pass
// was built: the pass's own for the term alone or the first term, none when the term is not in
// the pass.
std::optional<std::string> term_reason(const std::string& pass_name, const std::string& pass_reason,
                                       std::string_view term);

}  // namespace sphwall
