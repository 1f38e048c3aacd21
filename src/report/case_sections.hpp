// The sections of a case report built from summary.json. Each returns the section's context,
// or `false` (the section is left out) when the run has nothing for it.
#pragma once

#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace sphwall::report {

// The published values the case compares with (summary["paper_comparison"]).
mstch::node paper_section(const nlohmann::json& summary);

// The case's validation figures against their reference (summary["validation"]).
mstch::node validation_section(const nlohmann::json& summary);

// The wall's final state, extremes, overturned and rest times, and its contact history as a
// table of changes (summary["wall"]).
mstch::node wall_section(const nlohmann::json& summary);

// One row per effect and core phase: reason, calls, seconds and share of the step loop.
mstch::array effect_rows(const nlohmann::json& summary);

// Particles, steps, times, throughput and threads.
mstch::map run_statistics(const nlohmann::json& summary);

// The outcome in short sentences, each about one thing: what happened (stayed / slid x mm /
// tilted y° / overturned at t = X s), where the wall ends, when it came to rest (lying on its
// face at t = Y s) or that it was still moving, the limit-equilibrium checks beside the
// simulated onsets in numbers (report/limit_equilibrium_text.hpp), and the published result
// with the summary's note on it, a sentence each of its parts.
std::string outcome_sentence(const nlohmann::json& summary, const std::string& gravity_text);

}  // namespace sphwall::report
