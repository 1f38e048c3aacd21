#include "report/study_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"
#include "report/ensemble_section.hpp"
#include "report/figure_style.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"
#include "report/study_plots.hpp"
#include "report/uncertainty_section.hpp"

namespace sphwall::report {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;

namespace {

// The header of the study table: each column's title and the key its cells show.
mstch::array study_columns(const std::string& primary) {
  const std::pair<const char*, std::string> columns[] = {
      {"run", "run"},
      {"dx [mm]", "dx"},
      {"h/dx", contract::summary::kHOverDx},
      {"CFL", contract::summary::kCfl},
      {"particles", "particles"},
      {"steps", contract::summary::kSteps},
      {"threads", contract::summary::kThreads},
      {"wall time [s]", contract::summary::kWallSeconds},
      {"value", "qoi." + primary + ".value"},
      {"error", "qoi." + primary + ".error"}};
  mstch::array out;
  for (const auto& [header, column] : columns) {
    out.push_back(mstch::map{{"header", std::string(header)}, {"column", column}});
  }
  return out;
}

// How the study ran its runs, when not one at a time (study.json "jobs"): their wall times are
// those of runs that shared the machine.
std::string side_by_side(const nlohmann::json& study) {
  const int jobs = study.value(contract::study::kJobs, 1);
  return jobs > 1
             ? fmt::format(", {} at a time (each wall time measured with the others running)", jobs)
             : "";
}

// The study's figures that were drawn (study.json "plots"), each with its caption; for a
// figure not drawn, the caption says why.
mstch::array study_figures(const nlohmann::json& s, const std::string& primary,
                           const std::filesystem::path& study, const std::string& to_study) {
  const auto drawn = s.value(contract::study::kPlots, std::vector<std::string>());
  const auto has = [&](const char* file) {
    return std::find(drawn.begin(), drawn.end(), file) != drawn.end() &&
           std::filesystem::exists(study / contract::kPlotsFolder / file);
  };
  const auto src = [&](const char* file) { return to_study + contract::kPlotsFolder + "/" + file; };
  std::string name = quantity_style(primary).label;
  if (!name.empty()) name[0] = static_cast<char>(std::tolower(name[0]));
  mstch::array figures;
  if (has(contract::kQuantityVsDxPlot)) {
    figures.push_back(mstch::map{
        {"src", src(contract::kQuantityVsDxPlot)},
        {"alt", std::string("The quantity against dx")},
        {"caption",
         "The " + name +
             " of each run against its particle spacing; the thin grey "
             "lines bound the discretisation uncertainty of the finest run (the GCI band "
             "of a monotone series, the band of an oscillating one), the marker at dx = 0 "
             "the extrapolated value where the series converges monotonically."}});
  }
  if (has(contract::kQuantityVsCostPlot)) {
    figures.push_back(mstch::map{
        {"src", src(contract::kQuantityVsCostPlot)},
        {"alt", std::string("The quantity against wall time")},
        {"caption", std::string("The same against each run's wall time, the ensemble's seeds as "
                                "markers: what each resolution costs.")}});
  }
  if (has(contract::kErrorVsCostPlot)) {
    figures.push_back(
        mstch::map{{"src", src(contract::kErrorVsCostPlot)},
                   {"alt", std::string("Error against wall time")},
                   {"caption", std::string("Error of each run against its wall time (log–log).")}});
  } else if (!drawn.empty()) {
    figures.push_back(mstch::map{
        {"src", false},
        {"caption", "No error-against-cost figure: the " + name +
                        " has no analytical value "
                        "here and its series does not converge monotonically, so no run has an "
                        "error to plot; its uncertainty is in the table below."}});
  }
  return figures;
}

}  // namespace

namespace fs = std::filesystem;

fs::path study_of(const fs::path& run_folder) {
  const fs::path run = fs::absolute(run_folder).lexically_normal();
  // STUDY/ensemble/seed_K/ or STUDY/runs/VARIANT/dx_*/.
  if (run.parent_path().filename() == contract::kEnsembleFolder &&
      fs::exists(run.parent_path().parent_path() / contract::kStudyManifest)) {
    return run.parent_path().parent_path();
  }
  const fs::path study = run.parent_path().parent_path().parent_path();
  return fs::exists(study / contract::kStudyManifest) ? study : fs::path();
}

mstch::node study_section(const fs::path& run_folder) {
  const fs::path study = study_of(run_folder);
  if (study.empty()) return false;
  const nlohmann::json s = read_json_file((study / contract::kStudyManifest).string());
  const fs::path own = fs::absolute(run_folder).lexically_normal();
  const std::string to_study = fs::relative(study, own).generic_string() + "/";
  const std::string source = to_study + contract::kStudyManifest;
  const std::string primary = s.value("primary_quantity", std::string());

  mstch::array rows;
  mstch::array orders;
  bool in_refinement = false;  // this run is one of the refinement's
  const auto variants = s.value(contract::study::kVariants, nlohmann::json::array());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto& runs = variants[v].at(variant_keys::kRuns);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const std::string base = fmt::format("variants.{}.runs.{}.", v, r);
      mstch::array cells;
      // Each column is named by the key its cells' data-keys end with (the table contract).
      const auto add = [&](const std::string& key, double scale) {
        const auto value = number_at(runs[r], key.substr(base.size()));
        cells.push_back(value ? mstch::map{{"cell", number_cell(*value, {source, key}, scale)}}
                              : mstch::map{{"cell", false}, {"column", key.substr(base.size())}});
      };
      add(base + "dx", 1e3);
      add(base + contract::summary::kHOverDx, 1.0);
      add(base + contract::summary::kCfl, 1.0);
      add(base + "particles", 1.0);
      add(base + contract::summary::kSteps, 1.0);
      add(base + contract::summary::kThreads, 1.0);
      add(base + contract::summary::kWallSeconds, 1.0);
      add(base + "qoi." + primary + ".value", 1.0);
      add(base + "qoi." + primary + ".error", 1.0);
      const bool this_run =
          (study / runs[r].value(run_keys::kFolder, std::string())).lexically_normal() == own;
      in_refinement = in_refinement || this_run;
      rows.push_back(mstch::map{
          {"label", fmt::format("{} {}{}{}", variants[v].value(variant_keys::kName, std::string()),
                                runs[r].value(contract::summary::kKernel, std::string()),
                                this_run ? " (this run)" : "", reference_run_note(runs[r]))},
          {"cells", cells}});
    }
    if (const auto order = number_at(variants[v], "convergence." + primary + ".order")) {
      orders.push_back(fmt::format("{} for {} ({})", format_significant(*order, 3),
                                   variants[v].value(variant_keys::kName, std::string()),
                                   text_at(variants[v], "convergence." + primary + ".method")));
    }
  }
  std::string order_text;
  for (std::size_t k = 0; k < orders.size(); ++k) {
    order_text += (k ? "; " : "") + boost::get<std::string>(orders[k]);
  }
  mstch::map section{{"study_json", source}, {"ensemble", ensemble_section(s, source, study, own)}};
  if (!rows.empty()) {
    section["refinement"] = mstch::map{
        {"intro", fmt::format("{} a refinement study of {} runs{}. Quantity of interest: {}; its "
                              "error is taken against the analytical value where the case has "
                              "one, else against a Richardson extrapolation.",
                              in_refinement ? "This run is one of" : "The study holds", rows.size(),
                              side_by_side(s), primary)},
        {"columns", study_columns(primary)},
        {"runs", rows}};
  }
  if (!order_text.empty()) section["order"] = mstch::map{{"text", order_text}};
  section["uncertainty"] = uncertainty_table(s, source, false);
  section["time_step"] = uncertainty_table(s, source, true);
  if (rows.empty()) {
    section["no_refinement"] = mstch::map{
        {"text", std::string("This study ran one resolution only: a discretisation uncertainty "
                             "needs three (sphwall study --refine dx1,dx2,dx3), so none of its "
                             "figures has one.")}};
  }
  section["plots"] = study_figures(s, primary, study, to_study);
  return section;
}

std::string study_headline(const fs::path& run_folder) {
  const fs::path study = study_of(run_folder);
  if (study.empty()) return "";
  const nlohmann::json s = read_json_file((study / contract::kStudyManifest).string());
  const auto quantities = s.value("quantities", std::vector<std::string>());
  const std::string final_displacement =
      std::string("wall_") + contract::summary::wall::kFinalDisplacementX;
  const std::string quantity =
      std::find(quantities.begin(), quantities.end(), final_displacement) != quantities.end()
          ? final_displacement
          : s.value("primary_quantity", std::string());
  if (quantity.empty()) return "";
  const std::string sentence = uncertainty_sentence(s, quantity, false);
  return sentence.empty() ? "" : "Its study: " + sentence;
}

}  // namespace sphwall::report
