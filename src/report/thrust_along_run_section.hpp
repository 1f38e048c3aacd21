// The report's table of the run's thrust on the wall against the trial wedge's active thrust
// along the schedule (summary.json design_checks.thrust_along_run, docs/method.md §19), with a
// sentence computed from its first and last rows.
#pragma once

#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>

namespace sphwall::report {

// {rows: [{cells}], sentence}; false when the summary has no entry.
mstch::node thrust_along_run_section(const nlohmann::json& summary);

}  // namespace sphwall::report
