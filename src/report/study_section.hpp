// The "Accuracy and cost" section of a case report whose run belongs to a study
// (`sphwall study`: STUDY/runs/VARIANT/dx_*/ or STUDY/ensemble/seed_K/ beside STUDY/study.json):
// every run's error in the study's primary quantity against its wall time, the observed order of
// convergence of each variant, the discretisation uncertainty of every quantity beside the
// spread over the ensemble's seeds (report/uncertainty_section.hpp) and the study's figures
// (report/study_plots.hpp); with an ensemble, the spread of each quantity over its seeds
// (report/ensemble_section.hpp).
#pragma once

#include <filesystem>
#include <mstch/mstch.hpp>
#include <string>

namespace sphwall::report {

// The study folder a run folder belongs to, or empty.
std::filesystem::path study_of(const std::filesystem::path& run_folder);

// The section's context, or `false` when the run belongs to no study.
mstch::node study_section(const std::filesystem::path& run_folder);

// For the outcome: "Its study: " and the sentence of the wall's final displacement (else the
// study's primary quantity) with both error bars; empty when the run belongs to no study.
std::string study_headline(const std::filesystem::path& run_folder);

}  // namespace sphwall::report
