#include "report/ensemble_section.hpp"

#include <fmt/format.h>

#include "contract/run_folder.hpp"
#include "report/figure_style.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"

namespace sphwall::report {

namespace {

namespace keys = contract::study::ensemble;
namespace stats = keys::statistics;
namespace fs = std::filesystem;

// The header: each column's title and name (data-column).
mstch::array ensemble_columns() {
  const std::pair<const char*, const char*> columns[] = {
      {"quantity", "quantity"},    {"mean", stats::kMean}, {"std", stats::kStd},
      {"min", stats::kMin},        {"max", stats::kMax},   {"spread [%]", stats::kRelativeSpread},
      {"verdict", stats::kVerdict}};
  mstch::array out;
  for (const auto& [header, column] : columns) {
    out.push_back(mstch::map{{"header", std::string(header)}, {"column", std::string(column)}});
  }
  return out;
}

}  // namespace

std::string ensemble_sentence(const std::string& quantity, const nlohmann::json& s,
                              std::size_t runs) {
  const FigureStyle style = quantity_style(quantity);
  const auto shown = [&](const char* key, int digits) {
    const auto v = number_at(s, key);
    return v ? format_significant(*v * style.scale, digits) : std::string("—");
  };
  const std::size_t count = s.value(stats::kCount, std::size_t{0});
  const std::string verdict = s.value(stats::kVerdict, std::string());
  const auto spread = number_at(s, stats::kRelativeSpread);
  const std::string percent =
      spread ? format_significant(100.0 * *spread, 2) + " %" : std::string("undefined: mean 0");
  if (runs > count && count > 0) {
    return fmt::format("{}: in {} of {} seeds only: {}; where it happens, {}–{}.", style.label,
                       count, runs, verdict, shown(stats::kMin, 4),
                       with_unit(shown(stats::kMax, 4), style.unit));
  }
  if (verdict == keys::verdict::kReproducible) {
    return fmt::format("{} {} ± {} over {} seeds ({}): {}.", style.label, shown(stats::kMean, 4),
                       with_unit(shown(stats::kStd, 2), style.unit), count, percent, verdict);
  }
  if (verdict == keys::verdict::kChaotic) {
    return fmt::format("{} over {} seeds: {} (spread {}); the band is {}–{}, not one number.",
                       style.label, count, verdict, percent, shown(stats::kMin, 4),
                       with_unit(shown(stats::kMax, 4), style.unit));
  }
  return fmt::format("{}: {} completed run, no spread.", style.label, count);
}

mstch::node ensemble_section(const nlohmann::json& manifest, const std::string& source,
                             const fs::path& study, const fs::path& own_run) {
  const nlohmann::json* block = find_path(manifest, contract::study::kEnsemble);
  if (block == nullptr || !block->is_object()) return false;
  const nlohmann::json statistics = block->value(keys::kStatistics, nlohmann::json::object());
  mstch::array rows;
  mstch::array sentences;
  std::size_t completed = 0;
  for (const auto& run : block->value(keys::kRuns, nlohmann::json::array())) {
    completed +=
        run.value(keys::run::kStatus, std::string()) == contract::summary::status::kCompleted;
  }
  for (const auto& name : manifest.value("quantities", std::vector<std::string>())) {
    if (!statistics.contains(name)) continue;
    const nlohmann::json& s = statistics[name];
    const FigureStyle style = quantity_style(name);
    const std::string base =
        std::string(contract::study::kEnsemble) + "." + keys::kStatistics + "." + name + ".";
    mstch::array cells;
    const auto add = [&](const char* key, double scale, int digits) {
      const auto value = number_at(s, key);
      cells.push_back(
          value ? mstch::map{{"cell",
                              in_column(number_cell(*value, {source, base + key}, scale, digits),
                                        key)}}
                : mstch::map{{"cell", false}, {"column", std::string(key)}, {"text", std::string("—")}});
    };
    add(stats::kMean, style.scale, 6);
    add(stats::kStd, style.scale, 3);
    add(stats::kMin, style.scale, 6);
    add(stats::kMax, style.scale, 6);
    add(stats::kRelativeSpread, 100.0, 3);
    cells.push_back(mstch::map{{"cell", false},
                               {"column", std::string(stats::kVerdict)},
                               {"text", s.value(stats::kVerdict, std::string())}});
    rows.push_back(mstch::map{
        {"label", style.unit == "-" ? style.label : style.label + " [" + style.unit + "]"},
        {"cells", cells}});
    sentences.push_back(mstch::map{{"text", ensemble_sentence(name, s, completed)}});
  }
  // Which seed this run is, when it is one of the ensemble's.
  std::string this_run;
  for (const auto& run : block->value(keys::kRuns, nlohmann::json::array())) {
    const fs::path folder = study / run.value(keys::run::kFolder, std::string());
    if (folder.lexically_normal() == own_run) {
      this_run = fmt::format(" This run is seed {}.", run.value(keys::run::kSeed, 0));
    }
  }
  const auto dx = number_at(*block, keys::kDx);
  const std::string intro = fmt::format(
      "{} runs of the scene at dx = {} mm whose soil particles start moved by a pseudo-random "
      "offset of at most {} dx per coordinate, seeds 1 to {} (docs/method.md §26): how far "
      "small differences of the initial state grow. A quantity whose sample standard deviation "
      "stays below {} % of its mean is reproducible; otherwise chaotic, and its result is the "
      "band from min to max.{}",
      block->value(keys::kCount, 0), dx ? format_significant(*dx * 1e3, 4) : "—",
      fmt::format("{:g}", block->value(keys::kAmplitude, 0.0)), block->value(keys::kCount, 0),
      format_significant(100.0 * block->value(keys::kThreshold, keys::kReproducibleSpread), 2),
      this_run);
  return mstch::map{
      {"intro", intro}, {"columns", ensemble_columns()}, {"rows", rows}, {"sentences", sentences}};
}

}  // namespace sphwall::report
