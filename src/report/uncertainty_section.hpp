// A study's two error bars side by side (docs/method.md §26–27): for every study quantity, the
// discretisation uncertainty over dx (and over the Courant number, when the study varies it)
// beside the spread over the ensemble's seeds, at the dx and amplitude they ran at; which one
// dominates; and what the next halving would cost and remove. A table whose every number names
// its place in study.json, and a sentence a quantity.
#pragma once

#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sphwall::report {

// The block {intro, columns, rows, sentences} of the variant "baseline" over dx, or over the
// Courant number with `time_step`; false when the study has neither. `source` is study.json
// relative to the report.
mstch::node uncertainty_table(const nlohmann::json& study, const std::string& source,
                              bool time_step);

// One quantity's sentences: its finest value ± the discretisation uncertainty (or its band, or
// why there is none), ± the spread over the ensemble's seeds at the dx and amplitude they ran
// at, which dominates, and the next halving's cost.
std::string uncertainty_sentence(const nlohmann::json& study, const std::string& quantity,
                                 bool time_step);

// The dotted path, ending in '.', of `quantity`'s fit in study.json: the variant "baseline"'s
// over dx, or over the Courant number with `time_step`; none when the study has no such fit.
// Its discretisation uncertainty is under contract::study::fit::kUncertainty.
std::optional<std::string> quantity_fit_path(const nlohmann::json& study,
                                             const std::string& quantity, bool time_step);

// A run of the refinement carried in with --reference-run (app/study_reference_runs.hpp), in
// words after its dx: " (carried in, not run by this study: build B, date D)", with "; not
// counted: its scene differs at ..." where it does not count; empty for the study's own runs.
std::string reference_run_note(const nlohmann::json& run);

// The baseline's runs carried in with --reference-run, in study.json's order.
std::vector<nlohmann::json> carried_in_runs(const nlohmann::json& study);

// A sentence naming every carried-in run of the baseline's refinement and the build that ran
// it, for the reports that show the band it enters; empty when the study carried none in.
std::string reference_runs_sentence(const nlohmann::json& study);

// Where study.json holds the standard deviation of `quantity` over the ensemble's seeds.
std::string ensemble_std_key(const std::string& quantity);

// How the ensemble's spread was measured, in words from study.json's ensemble block: "3 seeds
// at dx = 200 mm, each soil lattice moved by up to 0.001 dx"; empty without an ensemble.
std::string ensemble_measured_at(const nlohmann::json& study);

}  // namespace sphwall::report
