// The report of a sweep folder: DIR/report.html with the variants' displacement, tilt and
// kinetic-energy curves overlaid, their final results against the swept value beside the
// published ones, and a table of every variant linking to its own report.
#pragma once

#include <filesystem>

namespace sphwall::report {

// Reads DIR/sweep.json and each variant's folder; rewrites the variants' reports with a link
// back. Returns the report's path; throws std::runtime_error naming a malformed file.
std::filesystem::path write_sweep_report(const std::filesystem::path& sweep_folder);

}  // namespace sphwall::report
