// sphwall study --reference-run DIR: a finished run of the study's scene, carried into the
// refinement of its own settings ("baseline") without running it again. It serves a spacing
// too costly for the study to repeat (the default case at dx 0.025 m takes 390,000 steps),
// whose figures the discretisation uncertainty should count. DIR holds the run's summary.json
// and scene.resolved.toml. The run counts only where its resolved scene is the study's at its
// dx, line for line; else study.json lists it with status "scene_differs" and the first line
// that differs, and no fit counts it. The build it ran on is its summary's git_sha, which
// study.json and the reports print beside it.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/study_command.hpp"

namespace sphwall {

struct ReferenceRun {
  std::filesystem::path source;  // DIR, as given
  nlohmann::json summary;        // its summary.json
  double dx = 0.0;               // its summary's dx
  std::string first_difference;  // the first line of its scene that differs; "" when none
};

// Reads and checks every --reference-run before anything runs: kOk, or kBadInput with the
// message on stderr (no folder, no readable summary.json or scene.resolved.toml, a run not
// completed, a dx that --refine or another reference already has).
int read_reference_runs(const StudyOptions& options, const std::vector<double>& spacings,
                        std::vector<ReferenceRun>& runs);

// Its entry in the baseline's runs (studies/study_run_entry.hpp, with run_folder "", null
// wall_seconds and the reference_run block); quantity names are appended to quantity_order.
nlohmann::json reference_run_entry(const ReferenceRun& run,
                                   std::vector<std::string>& quantity_order);

}  // namespace sphwall
