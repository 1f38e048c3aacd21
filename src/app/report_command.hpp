// `sphwall report OUT`: the HTML report of a run folder (OUT/report.html), of a sweep folder
// (OUT/report.html over its variants), of a study (OUT/report.html over its runs, and each
// run's own), or of a strength-reduction search (OUT/report.html over its trials), drawing a
// run's figures first when it has none.
#pragma once

#include <filesystem>
#include <optional>

#include "report/case_report.hpp"

namespace sphwall {

// Exit code: 0 written, 2 when OUT is none of these folders or its files are
// unreadable (the message names the file).
int report_command(const std::filesystem::path& folder);

// The report of one run folder, rendering its figures first when it has none; `parent`, the
// link to the report it belongs to. Same exit codes.
int case_report_command(const std::filesystem::path& run_folder, bool quiet = false,
                        const std::optional<report::ParentLink>& parent = std::nullopt);

}  // namespace sphwall
