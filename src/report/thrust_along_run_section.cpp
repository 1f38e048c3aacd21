#include "report/thrust_along_run_section.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>

#include "contract/run_folder.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"
#include "report/value_cells.hpp"

namespace sphwall::report {

namespace {

namespace keys = contract::summary;
namespace design = keys::design;
namespace tk = design::thrust_along_run;

// A ratio above this is "harder than the checks assume": 10 %, beyond the trial wedge's own
// error against Rankine and Coulomb (1e-6, its tests) and the series' averaging.
constexpr double kHarderRatio = 1.1;

std::string ratio_words(double ratio, double g) {
  return fmt::format("{}× at {} g", format_significant(ratio, 3), format_significant(g, 3));
}

}  // namespace

mstch::node thrust_along_run_section(const nlohmann::json& summary) {
  const std::string list = keys::path(keys::kDesignChecks, design::kThrustAlongRun);
  const nlohmann::json* entries = find_path(summary, list);
  if (entries == nullptr || !entries->is_array() || entries->empty()) return false;
  mstch::array rows;
  std::optional<double> first_ratio, last_ratio, first_g, last_g, largest_ratio;
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const std::string entry = fmt::format("{}.{}.", list, i);
    rows.push_back(mstch::map{
        {"cells", mstch::array{value_entry(summary, entry + design::kGravityOverG, "g"),
                               value_entry(summary, entry + tk::kTime, "time"),
                               value_entry(summary, entry + tk::kRunThrust, "run", 1e-3),
                               value_entry(summary, entry + tk::kWedgeThrust, "wedge", 1e-3),
                               value_entry(summary, entry + tk::kRatio, "ratio")}}});
    const auto ratio = number_at(summary, entry + tk::kRatio);
    const auto g = number_at(summary, entry + design::kGravityOverG);
    if (!ratio || !g) continue;
    if (!first_ratio) first_ratio = ratio, first_g = g;
    last_ratio = ratio, last_g = g;
    if (!largest_ratio || *ratio > *largest_ratio) largest_ratio = ratio;
  }
  std::string sentence;
  if (first_ratio && last_ratio) {
    sentence = fmt::format(
        "The run's horizontal thrust on the wall is {} and {} the trial wedge's active thrust.",
        ratio_words(*first_ratio, *first_g), ratio_words(*last_ratio, *last_g));
    if (*largest_ratio > kHarderRatio) {
      sentence +=
          " Where it exceeds it, the soil behind the wall is nearer its state at rest (the run "
          "starts from K0) than the active state the checks assume, and the wall is loaded harder "
          "than its factors F_s and F_t say.";
    } else {
      sentence += " The run's soil is in the active state the checks assume, within 10 %.";
    }
  } else {
    sentence = "The trial wedge gives no active thrust at these g: the soil stands by itself.";
  }
  return mstch::map{{"rows", rows}, {"sentence", sentence}};
}

}  // namespace sphwall::report
