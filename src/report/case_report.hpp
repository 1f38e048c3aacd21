// The report of one run folder: OUT/report.html and its stylesheet OUT/report.css, filled from
// summary.json, scene.resolved.toml and the rendered figures, with relative links only, so the
// folder opens offline and can be moved as a whole.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace sphwall::report {

struct ParentLink {
  std::string href;   // relative to the run folder, e.g. "../report.html"
  std::string label;  // e.g. "Sweep: base friction"
};

// Writes the report; returns its path. Throws std::runtime_error naming the file when
// summary.json or scene.resolved.toml is missing or malformed.
std::filesystem::path write_case_report(const std::filesystem::path& run_folder,
                                        const std::optional<ParentLink>& parent = std::nullopt);

}  // namespace sphwall::report
