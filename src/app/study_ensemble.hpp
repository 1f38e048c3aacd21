// The ensemble of `sphwall study --ensemble N` (docs/method.md §26): N runs of the scene that
// differ only by the seed of the lattice perturbation (seeds 1..N, amplitude --perturbation),
// each a run folder STUDY/ensemble/seed_K/, and the spread of each study quantity over them,
// as the block study.json holds under contract::study::kEnsemble.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/study_command.hpp"
#include "app/study_runs.hpp"

namespace sphwall {

// The ensemble's runs at `dx` (none: the scene's own), seeds 1 … N.
std::vector<StudyRun> ensemble_runs(const StudyOptions& options, std::optional<double> dx);

// The ensemble's block from its runs' summaries, once they ran; the study quantities met first
// are appended to `quantity_order`.
void collect_ensemble(const StudyOptions& options, std::optional<double> dx,
                      nlohmann::json& block, std::vector<std::string>& quantity_order);

// The ensemble's table on the terminal: each quantity's mean, std, extremes, spread, verdict.
void print_ensemble(const nlohmann::json& block, const std::vector<std::string>& quantity_order);

}  // namespace sphwall
