#include "report/study_plots.hpp"

#include <algorithm>
#include <optional>

#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"
#include "report/figure_style.hpp"
#include "report/figures_module.hpp"
#include "report/json_path.hpp"

namespace sphwall::report {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;
namespace qoi_keys = contract::study::variant::run::quantity;

namespace {

namespace fs = std::filesystem;
namespace keys = contract::study;
namespace un = keys::uncertainty;
namespace kinds = keys::uncertainty::kind;
using nlohmann::json;

constexpr render::ImageSize kSize{1200, 800};
constexpr std::array<unsigned char, 3> kBandColour{120, 120, 120};

std::string axis_title(const FigureStyle& style) {
  return style.unit == "-" ? style.label : style.label + " [" + style.unit + "]";
}

// (x, value) of each completed run of `variant` that recorded `quantity`, x read by `x_of`
// (none: the run has no such x, as a carried-in run has no wall time of the study's).
template <class X>
std::vector<std::pair<double, double>> points(const json& variant, const std::string& quantity,
                                              double scale, X x_of) {
  std::vector<std::pair<double, double>> out;
  for (const auto& run : variant[variant_keys::kRuns]) {
    if (run[contract::summary::kStatus] != contract::summary::status::kCompleted) continue;
    if (!run[run_keys::kQuantities].contains(quantity)) continue;
    const std::optional<double> x = x_of(run);
    if (!x) continue;
    out.emplace_back(*x,
                     run[run_keys::kQuantities][quantity][qoi_keys::kValue].get<double>() * scale);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void set_line(render::LineChart& chart, const std::string& label,
              const std::vector<std::pair<double, double>>& p, bool first) {
  render::ChartLine line{label, {}, {}};
  for (const auto& [x, y] : p) line.x.push_back(x), line.y.push_back(y);
  if (first) {
    chart.label = label;
    chart.x = std::move(line.x);
    chart.y = std::move(line.y);
  } else {
    chart.more_lines.push_back(std::move(line));
  }
}

// The chart of `quantity` against the x that `x_of` reads from a run, every variant a line
// (the first the chart's own); the largest x drawn, or none when no variant has a value.
template <class X>
std::optional<double> variant_lines(const json& study, const std::string& quantity,
                                    const std::string& x_title, const std::string& what, X x_of,
                                    render::LineChart& chart) {
  const FigureStyle style = quantity_style(quantity);
  chart.title = style.label + " against " + what;
  chart.x_title = x_title;
  chart.y_title = axis_title(style);
  chart.point_markers = true;
  chart.legend = true;
  std::optional<double> x_end;
  for (const auto& variant : study[keys::kVariants]) {
    const auto p = points(variant, quantity, style.scale, x_of);
    if (p.empty()) continue;
    set_line(chart, variant[variant_keys::kName].get<std::string>(), p, !x_end);
    x_end = std::max(x_end.value_or(p.back().first), p.back().first);
  }
  return x_end;
}

// A thin horizontal line at y from x = 0 to `x_end`.
render::ChartLine level(const std::string& label, double y, double x_end) {
  return {label, {0.0, x_end}, {y, y}, kBandColour, true};
}

// The quantity against dx [mm]: every variant a line, the baseline's extrapolate at dx = 0 and
// its uncertainty's band.
bool quantity_vs_dx(const json& study, const std::string& quantity, render::LineChart& chart) {
  const FigureStyle style = quantity_style(quantity);
  const auto end = variant_lines(
      study, quantity, "dx [mm]", "the particle spacing",
      [](const json& run) { return std::optional(run[run_keys::kDx].get<double>() * 1e3); },
      chart);
  if (!end) return false;
  const double dx_end = *end;
  const json* u = find_path(study, keys::kVariants);
  if (u != nullptr && !u->empty()) {
    u = find_path((*u)[0],
                  std::string(keys::kConvergence) + "." + quantity + "." + keys::fit::kUncertainty);
  }
  if (u != nullptr) {
    const std::string kind = u->value(un::kKind, std::string());
    if (const auto ext = number_at(*u, un::kExtrapolatedValue); ext && kind == kinds::kMonotone) {
      chart.reference.emplace_back(0.0, *ext * style.scale);
      chart.reference_label = "extrapolated to dx = 0";
    }
    const auto low = number_at(*u, un::kBandLow), high = number_at(*u, un::kBandHigh);
    if (low && high && kind != kinds::kUnchanged) {
      const std::string name = kind == kinds::kMonotone ? "GCI band"
                               : kind == kinds::kOscillatory || kind == kinds::kFinestAgree
                                   ? "band of the three"
                                   : "range (divergent)";
      chart.more_lines.push_back(level(name + " (upper)", *high * style.scale, dx_end));
      chart.more_lines.push_back(level(name + " (lower)", *low * style.scale, dx_end));
    }
  }
  return true;
}

// The quantity against wall time: every variant a line; the ensemble's seeds as markers.
bool quantity_vs_cost(const json& study, const std::string& quantity, render::LineChart& chart) {
  const FigureStyle style = quantity_style(quantity);
  const auto end = variant_lines(
      study, quantity, "wall time [s]", "cost",
      [](const json& run) { return number_at(run, contract::summary::kWallSeconds); }, chart);
  if (!end) return false;
  if (const json* runs =
          find_path(study, std::string(keys::kEnsemble) + "." + keys::ensemble::kRuns)) {
    for (const auto& run : *runs) {
      const json* q =
          find_path(run, std::string(keys::ensemble::run::kQuantities) + "." + quantity);
      const auto seconds = number_at(run, keys::ensemble::run::kWallSeconds);
      if (q != nullptr && q->is_number() && seconds) {
        chart.reference.emplace_back(*seconds, q->get<double>() * style.scale);
      }
    }
    if (!chart.reference.empty()) chart.reference_label = "ensemble seeds";
  }
  return true;
}

}  // namespace

bool has_errors(const json& study, const std::string& quantity) {
  for (const auto& variant : study[keys::kVariants]) {
    for (const auto& run : variant[variant_keys::kRuns]) {
      const json* e = find_path(run, "qoi." + quantity + ".error");
      if (e != nullptr && e->is_number() && e->get<double>() > 0.0) return true;
    }
  }
  return false;
}

std::vector<std::string> write_study_plots(const json& study, const std::string& quantity,
                                           const fs::path& plots_folder) {
  std::vector<std::string> written;
  FiguresModule figures;
  render::LineChart chart;
  if (quantity_vs_dx(study, quantity, chart)) {
    figures->plot(chart, kSize, plots_folder / contract::kQuantityVsDxPlot);
    written.push_back(contract::kQuantityVsDxPlot);
  }
  chart = render::LineChart();
  if (quantity_vs_cost(study, quantity, chart)) {
    figures->plot(chart, kSize, plots_folder / contract::kQuantityVsCostPlot);
    written.push_back(contract::kQuantityVsCostPlot);
  }
  if (has_errors(study, quantity)) {
    figures->plot_error_vs_cost(study, quantity, plots_folder / contract::kErrorVsCostPlot);
    written.push_back(contract::kErrorVsCostPlot);
  }
  return written;
}

}  // namespace sphwall::report
