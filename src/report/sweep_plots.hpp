// The figures of a sweep report, drawn into DIR/plots/ with the renderer's chart plotter.
#pragma once

#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sphwall::report {

struct SweepRun {
  std::string name;
  std::filesystem::path folder;
  nlohmann::json summary;  // null when the variant has not run
  std::optional<double> swept_value;  // its value of the plotted dimension
};

struct SweepFigure {
  std::string src;  // relative to the sweep folder
  std::string title;
};

// Overlaid time histories of every variant with a series, and the final displacement and tilt
// against the swept value (when a dimension is numeric) with the published values as markers.
std::vector<SweepFigure> write_sweep_plots(const std::vector<SweepRun>& runs,
                                           const std::string& swept_label,
                                           const std::filesystem::path& sweep_folder);

}  // namespace sphwall::report
