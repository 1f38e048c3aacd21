#include "report/study_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"
#include "core/atomic_file.hpp"
#include "report/figure_style.hpp"
#include "report/headline_table.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"
#include "report/templates.hpp"
#include "report/uncertainty_section.hpp"

namespace sphwall::report {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
namespace keys = contract::study;
namespace un = keys::uncertainty;
namespace stats = keys::ensemble::statistics;

const std::string kSource = contract::kStudyManifest;

// Which error bar is the larger, in words; empty when one is missing.
std::string dominant(const json& study, const std::string& u_key, const std::string& std_key) {
  const auto u = number_at(study, u_key);
  const auto s = number_at(study, std_key);
  if (!u || !s) return "";
  return *u > *s ? "discretisation" : "seeds";
}

// The first table: a row a study quantity.
mstch::node headline(const json& study) {
  HeadlineTable t({{"quantity", "quantity"},
                   {"value", "finest run"},
                   {"mean", "mean over seeds"},
                   {"unit", "unit"},
                   {"uncertainty", "± U over dx"},
                   {"band_low", "band over dx: from"},
                   {"band_high", "to"},
                   {un::kKind, "convergence"},
                   {"seeds_std", "std over seeds"},
                   {"dominant", "larger error bar"}});
  for (const auto& quantity : study.value("quantities", std::vector<std::string>())) {
    const FigureStyle style = quantity_style(quantity);
    const auto fit = quantity_fit_path(study, quantity, false);
    const std::string spread = ensemble_std_key(quantity);
    const std::string mean = std::string(keys::kEnsemble) + "." + keys::ensemble::kStatistics +
                             "." + quantity + "." + stats::kMean;
    if (!fit && !number_at(study, mean)) continue;
    t.add_row(style.label);
    const auto number = [&](const std::string& key, const char* column, double scale, int digits) {
      if (const auto v = number_at(study, key)) t.number(column, *v, {kSource, key}, scale, digits);
    };
    std::string u_key;
    if (fit) {
      const std::string u = *fit + keys::fit::kUncertainty + ".";
      u_key = u + un::kUncertainty;
      number(u + un::kValues + ".0", "value", style.scale, 4);
    } else {
      number(mean, "mean", style.scale, 4);
    }
    t.text("unit", style.unit, "unit");
    if (fit) {
      const std::string u = *fit + keys::fit::kUncertainty + ".";
      const std::string kind = text_at(study, u + un::kKind);
      if (number_at(study, u_key)) {
        number(u_key, "uncertainty", style.scale, 3);
      } else {
        t.text("uncertainty", "none");
      }
      number(u + un::kBandLow, "band_low", style.scale, 4);
      number(u + un::kBandHigh, "band_high", style.scale, 4);
      t.text(un::kKind, kind == un::kind::kTooFew ? "needs three runs" : kind);
    }
    number(spread, "seeds_std", style.scale, 3);
    if (const std::string d = dominant(study, u_key, spread); !d.empty()) t.text("dominant", d);
  }
  return t.context();
}

// Every run, a link to its report: its dx, particles, wall time and the primary quantity.
mstch::node runs_table(const json& study, const fs::path& folder) {
  const std::string primary = study.value("primary_quantity", std::string());
  const FigureStyle style = quantity_style(primary);
  HeadlineTable t(
      {{"run", "run"},
       {"dx", "dx [mm]"},
       {"particles", "particles"},
       {"threads", "threads"},
       {"wall_seconds", "wall time [s]"},
       {"value", primary.empty()
                     ? std::string("value")
                     : style.label + (style.unit == "-" ? "" : " [" + style.unit + "]")}});
  const auto link = [&](const std::string& run_folder) {
    return !run_folder.empty() && fs::exists(folder / run_folder / contract::kReport)
               ? run_folder + "/" + contract::kReport
               : std::string();
  };
  const auto variants = study.value(keys::kVariants, json::array());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto runs = variants[v].value(variant_keys::kRuns, json::array());
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const std::string base = fmt::format("{}.{}.runs.{}.", keys::kVariants, v, r);
      t.add_row(fmt::format("{} dx = {} mm{}", variants[v].value(variant_keys::kName, std::string()),
                            format_significant(runs[r].value(run_keys::kDx, 0.0) * 1e3, 4),
                            reference_run_note(runs[r])),
                link(runs[r].value(run_keys::kFolder, std::string())));
      for (const auto& [key, scale] : {std::pair<std::string, double>{"dx", 1e3},
                                       {"particles", 1.0},
                                       {"threads", 1.0},
                                       {"wall_seconds", 1.0}}) {
        if (const auto x = number_at(study, base + key))
          t.number(key, *x, {kSource, base + key}, scale);
      }
      const std::string q = base + "qoi." + primary + ".value";
      if (const auto x = number_at(study, q)) t.number("value", *x, {kSource, q}, style.scale);
    }
  }
  namespace e = keys::ensemble;
  const auto runs = find_path(study, std::string(keys::kEnsemble) + "." + e::kRuns);
  for (std::size_t k = 0; runs != nullptr && runs->is_array() && k < runs->size(); ++k) {
    const std::string base = fmt::format("{}.{}.{}.", keys::kEnsemble, e::kRuns, k);
    t.add_row(fmt::format("ensemble seed {}", (*runs)[k].value(e::run::kSeed, 0)),
              link((*runs)[k].value(e::run::kFolder, std::string())));
    const std::string dx = std::string(keys::kEnsemble) + "." + e::kDx;
    if (const auto x = number_at(study, dx)) t.number("dx", *x, {kSource, dx}, 1e3);
    const std::string seconds = base + e::run::kWallSeconds;
    if (const auto x = number_at(study, seconds)) t.number("wall_seconds", *x, {kSource, seconds});
    const std::string q = base + e::run::kQuantities + "." + primary;
    if (const auto x = number_at(study, q)) t.number("value", *x, {kSource, q}, style.scale);
  }
  return t.context();
}

mstch::array figures(const json& study, const fs::path& folder) {
  const std::pair<const char*, const char*> captions[] = {
      {contract::kQuantityVsDxPlot,
       "The primary quantity of each run against its particle spacing, with the band of the "
       "finest run's discretisation uncertainty."},
      {contract::kQuantityVsCostPlot,
       "The same against each run's wall time, the ensemble's seeds as markers."},
      {contract::kErrorVsCostPlot, "Error of each run against its wall time (log–log)."}};
  const auto drawn = study.value(keys::kPlots, std::vector<std::string>());
  mstch::array out;
  for (const auto& [file, caption] : captions) {
    if (std::find(drawn.begin(), drawn.end(), file) == drawn.end()) continue;
    const std::string src = std::string(contract::kPlotsFolder) + "/" + file;
    if (!fs::exists(folder / src)) continue;
    out.push_back(mstch::map{{"src", src}, {"caption", std::string(caption)}});
  }
  return out;
}

// The study's title: the finest baseline run's, else its scene file's name.
std::string title_of(const json& study, const fs::path& folder) {
  std::string title = fs::path(study.value("scene", std::string("study"))).stem().string();
  double finest = 0.0;
  for (const auto& variant : study.value(keys::kVariants, json::array())) {
    if (variant.value(variant_keys::kName, std::string()) != variant_keys::kBaseline) continue;
    for (const auto& run : variant.value(variant_keys::kRuns, json::array())) {
      const fs::path summary =
          folder / run.value(run_keys::kFolder, std::string()) / contract::kSummary;
      const double dx = run.value(run_keys::kDx, 0.0);
      if (!fs::exists(summary) || (finest > 0.0 && dx >= finest)) continue;
      const std::string t = text_at(read_json_file(summary.string()), contract::summary::kTitle);
      if (!t.empty()) {
        title = t;
        finest = dx;
      }
    }
  }
  return title;
}

}  // namespace

fs::path write_study_report(const fs::path& folder) {
  const json study = read_json_file((folder / contract::kStudyManifest).string());
  mstch::array sentences, notes;
  for (const auto& quantity : study.value("quantities", std::vector<std::string>())) {
    if (const std::string s = uncertainty_sentence(study, quantity, false); !s.empty()) {
      sentences.push_back(mstch::map{{"text", s}});
    }
  }
  const auto refine = study.value("refine", std::vector<double>());
  std::string kind = fmt::format("{} resolution{}", refine.size(), refine.size() == 1 ? "" : "s");
  if (const std::size_t carried = carried_in_runs(study).size(); carried > 0) {
    kind += fmt::format(" run here and {} carried in", carried);
  }
  if (const std::string where = ensemble_measured_at(study); !where.empty()) {
    kind += ", an ensemble of " + where;
    notes.push_back(mstch::map{
        {"text", "The std over seeds is measured over " + where + " (docs/method.md §26)."}});
  }
  if (!refine.empty()) {
    notes.push_back(mstch::map{
        {"text", std::string("U and the band over dx are those of the three finest runs (Celik "
                             "et al. 2008, docs/method.md §27): none where the series diverges, "
                             "whose band then bounds the error from below.")}});
  }
  if (const std::string carried = reference_runs_sentence(study); !carried.empty()) {
    notes.push_back(mstch::map{{"text", carried}});
  }
  const mstch::array plots = figures(study, folder);
  mstch::map page{
      {"title", title_of(study, folder)},
      {"kind", kind},
      {"scene", fs::path(study.value("scene", std::string())).filename().string()},
      {"headline", headline(study)},
      {"notes", notes},
      {"sentences", sentences},
      {"runs", runs_table(study, folder)},
      {"plots", plots},
      {"has_plots", !plots.empty()},
      {"logs", fs::exists(folder / contract::kLogsFolder)},
  };
  return write_report_page(folder, "study", page);
}

}  // namespace sphwall::report
