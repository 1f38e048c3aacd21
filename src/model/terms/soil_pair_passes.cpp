#include "model/terms/soil_pair_passes.hpp"

#include <algorithm>
#include <iterator>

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

// A term's part of a fused pass's reason (term_reason reads it back).
std::string with_term(std::string_view term, const std::string& reason) {
  return "; " + std::string(term) + " " + reason;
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
  if (viscous) forces_reason += with_term(ArtificialViscosity::kName, "listed in effects");
  if (tensile) forces_reason += with_term(ArtificialStress::kName, *tensile);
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

std::optional<std::string> term_reason(const std::string& pass_name, const std::string& pass_reason,
                                       std::string_view term) {
  if (pass_name == term) return pass_reason;
  if (pass_name.substr(0, pass_name.find('+')) == term) {
    return pass_reason.substr(0, pass_reason.find("; "));  // the first term's is the pass's own
  }
  // The pass's terms after the first, in order; the term's part ends where the next one's starts.
  std::vector<std::string> later;
  for (std::size_t start = pass_name.find('+'); start != std::string::npos;) {
    const std::size_t end = pass_name.find('+', start + 1);
    later.push_back(pass_name.substr(start + 1, end == std::string::npos ? end : end - start - 1));
    start = end;
  }
  const auto it = std::find(later.begin(), later.end(), term);
  if (it == later.end()) return std::nullopt;
  const std::string marker = "; " + std::string(term) + " ";
  const std::size_t at = pass_reason.find(marker);
  if (at == std::string::npos) return std::nullopt;
  std::size_t end = std::string::npos;
  if (std::next(it) != later.end()) end = pass_reason.find("; " + *std::next(it) + " ", at);
  const std::size_t from = at + marker.size();
  return pass_reason.substr(from, end == std::string::npos ? end : end - from);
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
