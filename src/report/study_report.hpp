// The report of a study folder (`sphwall report STUDY`): STUDY/report.html, whose first table
// holds each study quantity's headline figures (the finest run's value, the discretisation
// uncertainty U and band over dx, the kind of convergence, the standard deviation over the
// ensemble's seeds and which dominates; the mean over the seeds where the study ran no
// refinement), every number traced to study.json; then a sentence a quantity
// (report/uncertainty_section.hpp), every run with a link to its own report, and the study's
// figures. Each run's case report holds the same figures in its "Accuracy and cost" section.
#pragma once

#include <filesystem>

namespace sphwall::report {

std::filesystem::path write_study_report(const std::filesystem::path& folder);

}  // namespace sphwall::report
