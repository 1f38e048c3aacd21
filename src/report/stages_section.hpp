// The report's "Load stages" section: each stage of summary.json's `stages` (run/load_stages,
// docs/method.md §15a–b) with its time span and damping, and where a quasi-static stage ends its
// kinetic energy and unbalanced-force ratio against its target.
#pragma once

#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>

namespace sphwall::report {

// `false` when the run has no stages.
mstch::node stages_section(const nlohmann::json& summary);

}  // namespace sphwall::report
