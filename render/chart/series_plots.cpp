#include "render/chart/series_plots.hpp"

#include <algorithm>
#include <cmath>

#include "render/chart/chart_plotter.hpp"
#include "render/chart/plot_catalogue.hpp"
#include "render/input_error.hpp"

#include "contract/run_folder.hpp"

namespace sphwall::render {

std::vector<std::pair<double, double>> reference_markers(const std::string& column,
                                                         const RunInfo& info, double t_end) {
  const contract::WallColumns wall = contract::wall_columns(0);
  if (column == wall.dx && info.paper_displacement_mm) return {{t_end, *info.paper_displacement_mm}};
  if (column == wall.tilt && info.paper_tilt_deg) return {{t_end, *info.paper_tilt_deg}};
  return {};
}

std::vector<std::filesystem::path> write_series_plots(const SeriesTable& series,
                                                      const RunInfo& info,
                                                      const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> written;
  const SeriesColumn* time = series.find(contract::column::kTime);
  if (!time || series.rows() == 0) return written;

  std::vector<PlotSpec> present;
  for (const auto& spec : plot_catalogue()) {
    const SeriesColumn* column = series.find(spec.column);
    if (!column) continue;
    if (column->unit != spec.column_unit) {
      throw InputError("series.csv column '" + spec.column + "' is in '" + column->unit +
                       "', expected '" + spec.column_unit + "'");
    }
    present.push_back(spec);
  }
  if (present.empty()) return written;

  std::filesystem::create_directories(folder);
  ChartPlotter plotter(kPlotSize);
  for (const PlotSpec& spec : present) {
    LineChart chart;
    chart.title = spec.title;
    chart.x_title = "t [s]";
    chart.y_title = spec.axis_title;
    chart.x = time->values;
    chart.reference_label = "paper";
    chart.reference = reference_markers(spec.column, info, time->values.back());
    for (const double value : series.find(spec.column)->values) {
      double y = spec.factor * value;
      if (spec.log_range) {
        y = std::isfinite(y) ? std::clamp(y, spec.log_range->first, spec.log_range->second)
                             : spec.log_range->first;
      }
      chart.y.push_back(y);
    }
    chart.log_y_range = spec.log_range;
    written.push_back(folder / spec.file);
    plotter.plot(chart, written.back());
  }
  return written;
}

}  // namespace sphwall::render
