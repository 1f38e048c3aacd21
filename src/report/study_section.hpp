// The "Accuracy and cost" section of a case report whose run belongs to a study
// (`sphwall study`: STUDY/runs/VARIANT/dx_*/ or STUDY/ensemble/seed_K/ beside STUDY/study.json):
// every run's error in the study's primary quantity against its wall time, the observed order of
// convergence of each variant, and the error-against-cost plot; with an ensemble, the spread of
// each quantity over its seeds (report/ensemble_section.hpp).
#pragma once

#include <filesystem>
#include <mstch/mstch.hpp>

namespace sphwall::report {

// The study folder a run folder belongs to, or empty.
std::filesystem::path study_of(const std::filesystem::path& run_folder);

// The section's context, or `false` when the run belongs to no study.
mstch::node study_section(const std::filesystem::path& run_folder);

}  // namespace sphwall::report
