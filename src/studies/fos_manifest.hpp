// DIR/fos.json of a strength-reduction search (`sphwall fos`): the search's settings, every
// trial's verdict read from its run folder DIR/trials/F_x.xxxx/summary.json, the rounds, the
// bracket, the factor of safety and the status in words, and the scene's limit-equilibrium
// factors beside it. Keys: contract::fos.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/fos_search.hpp"

namespace sphwall {

// "trials/F_1.2500": a trial's folder relative to the search's.
std::filesystem::path fos_trial_path(double factor);

// Trial F's entry of fos.json, from DIR/trials/F_x/summary.json: the strength_reduction verdict
// of a completed run, or failed by numerical_failure for a run that stopped (exit 3); `failed`
// is null while the trial has no verdict (not run, interrupted, killed, a run without the
// strength_reduction object).
nlohmann::json fos_trial_record(const std::filesystem::path& fos_folder, double factor, int round);

// The trial's folder holds a verdict for this very scene (its scene.resolved.toml is
// `resolved_scene_text`).
bool fos_trial_decided(const std::filesystem::path& fos_folder, double factor,
                       const std::string& resolved_scene_text);

struct FosRecord {
  std::filesystem::path scene;
  std::vector<std::string> overrides;
  FosSearchSettings settings;
  FosSearch search;
  // A trial of the last round ran and left no verdict: the search cannot go on.
  std::vector<double> without_verdict;
  double dx = 0.0;          // the trials' particle spacing, m
  double coarser_dx = 0.0;  // the companion search's in DIR/coarser/; 0: none
};

nlohmann::json fos_manifest(const FosRecord& record, const std::filesystem::path& fos_folder);

}  // namespace sphwall
