#include "render/chart/study_plot.hpp"

#include "contract/run_folder.hpp"
#include "render/chart/chart_plotter.hpp"

namespace sphwall::render {

void plot_error_vs_cost(const nlohmann::json& study, const std::string& quantity,
                        const std::filesystem::path& png) {
  LineChart chart;
  chart.title = "Error against cost: " + quantity;
  chart.x_title = "wall time [s]";
  chart.y_title = "error of " + quantity;
  chart.log_axes = true;
  chart.reference_label = "varied settings";
  for (const auto& variant : study["variants"]) {
    const bool baseline = variant["name"] == "baseline";
    for (const auto& run : variant["runs"]) {
      if (!run["qoi"].contains(quantity)) continue;
      const auto& error = run["qoi"][quantity]["error"];
      // A run carried into the study (--reference-run) has no wall time of the study's.
      const auto& wall = run[contract::summary::kWallSeconds];
      const double seconds = wall.is_number() ? wall.get<double>() : 0.0;
      if (!error.is_number() || !(error.get<double>() > 0.0) || !(seconds > 0.0)) continue;
      if (baseline) {
        chart.x.push_back(seconds);
        chart.y.push_back(error.get<double>());
      } else {
        chart.reference.emplace_back(seconds, error.get<double>());
      }
    }
  }
  ChartPlotter plotter(ImageSize{1200, 800});
  plotter.plot(chart, png);
}

}  // namespace sphwall::render
