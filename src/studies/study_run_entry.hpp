// One run of a study's refinement as study.json lists it (contract/study_manifest_keys.hpp,
// variants.K.runs.R): its spacing, folder and figures under the summary's keys, and the value
// of each of its quantities (studies/study_quantities.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sphwall {

// From the run's summary.json (`summary`; a missing one gives status "missing"). Each quantity
// name not yet in `quantity_order` is appended to it, in the order study_quantities lists them.
nlohmann::json study_run_entry(double dx, const std::string& folder, const nlohmann::json& summary,
                               std::vector<std::string>& quantity_order);

}  // namespace sphwall
