#include "report/stages_section.hpp"

#include <fmt/format.h>

#include <string>

#include "contract/summary_keys.hpp"
#include "report/json_path.hpp"
#include "report/summary_rows.hpp"

namespace sphwall::report {

namespace {

namespace keys = contract::summary;
namespace st = contract::summary::stage;

std::string damping_text(const nlohmann::json& d) {
  namespace dm = st::damping;
  const std::string kind = d.value(dm::kKind, std::string(dm::kNone));
  if (kind == dm::kLocal) {
    return fmt::format("Cundall's local damping, α = {:g}", d.value(dm::kFactor, 0.0));
  }
  if (kind == dm::kViscous) {
    return fmt::format("viscous −ζv, ζ = {:g} s⁻¹", d.value(dm::kRate, 0.0));
  }
  if (kind == dm::kRayleighMass) {
    return fmt::format("Rayleigh, mass-proportional: ξ = {:g} at {:g} Hz", d.value(dm::kDampingRatio, 0.0),
                       d.value(dm::kFrequency, 0.0));
  }
  return "none (undamped dynamics)";
}

}  // namespace

mstch::node stages_section(const nlohmann::json& summary) {
  const nlohmann::json* stages = find_path(summary, keys::kStages);
  if (stages == nullptr || !stages->is_array() || stages->empty()) return false;
  mstch::array rows;
  int missed = 0;
  for (std::size_t i = 0; i < stages->size(); ++i) {
    const nlohmann::json& s = (*stages)[i];
    const std::string base = fmt::format("{}.{}.", keys::kStages, i);
    const std::string label = fmt::format("stage {}: {}", i + 1, s.value(st::kKind, std::string()));
    rows.push_back(text_row(label, "s",
                            fmt::format("{:g} to {:g}", s.value(st::kFrom, 0.0),
                                        s.value(st::kUntil, 0.0))));
    rows.push_back(text_row("  its damping", "", damping_text(s.value(st::kDamping, nlohmann::json::object()))));
    if (s.value(st::kAdvance, std::string()) == st::advance::kEquilibrium) {
      std::string held = fmt::format("in equilibrium: held while R > {:g} (eq. 15a.3)",
                                     s.value(st::kRatioTarget, 0.0));
      if (s.contains(st::kWallSpeedTarget)) {
        held += fmt::format(" or a wall moves faster than {:g} mm/s (eq. 15a.5)",
                            1e3 * s.value(st::kWallSpeedTarget, 0.0));
      }
      rows.push_back(text_row("  its load advanced", "", held));
      add_row(rows, summary, base + st::kHeldTime, "  step time its holds took", "s");
      add_row(rows, summary, base + st::kHoldsLetGo, "  holds let go at hold_limit (whole stage)",
              "-");
    } else if (s.contains(st::kAdvance)) {
      rows.push_back(text_row("  its load advanced", "", "at the schedule's rate"));
    }
    add_row(rows, summary, base + st::kEndKineticEnergy, "  kinetic energy at its end", "J/m");
    add_row(rows, summary, base + st::kEndRatio, "  unbalanced-force ratio R at its end", "-");
    add_row(rows, summary, base + st::kEndRatioMax, "  its largest particle value R_max", "-");
    if (s.contains(st::kBelowTarget) && !s[st::kBelowTarget].get<bool>()) ++missed;
  }
  const std::string sentence =
      missed == 0
          ? "Every quasi-static stage ends with its unbalanced-force ratio below its target."
          : fmt::format("{} of the quasi-static stages end{} with the unbalanced-force ratio above "
                        "its target: by that measure the state at {} end is not in equilibrium.",
                        missed, missed == 1 ? "s" : "", missed == 1 ? "its" : "their");
  return mstch::map{{"sentence", sentence}, {"rows", rows}};
}

}  // namespace sphwall::report
