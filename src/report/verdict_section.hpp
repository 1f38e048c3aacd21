// The case report's first screen: under the title, one table of the run's headline figures
// (report/headline_table.hpp), every number traced to summary.json, or to the study's
// study.json for its error bars:
//   - the wall's final displacement and tilt, with, where the run belongs to a study, the
//     discretisation uncertainty U and band over dx of the study's three finest runs and the
//     standard deviation over the ensemble's seeds (docs/method.md §26–27);
//   - when it overturned, and whether and when it came to rest;
//   - each design check at the design g with its factor, limit and verdict: sliding,
//     overturning, the middle third, the slope, and the factors under the at-rest thrusts
//     (K0, and the elastic ground's with the wall at its soil friction);
//   - where the scene shakes, k_h, K_AE, F_s under k_h, k_y, Newmark's displacement, the run's
//     and their ratio;
//   - the paper's figures and the run's ratio to them.
// A row is there only when its figure is; sentences under the table say where the error bars
// were measured.
#pragma once

#include <filesystem>
#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>

namespace sphwall::report {

// {table, notes}, or false when the summary has none of the figures.
mstch::node verdict_section(const nlohmann::json& summary,
                            const std::filesystem::path& run_folder);

}  // namespace sphwall::report
