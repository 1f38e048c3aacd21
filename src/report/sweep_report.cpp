#include "report/sweep_report.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "contract/run_folder.hpp"
#include "core/atomic_file.hpp"
#include "model/scene_parameters.hpp"
#include "report/case_report.hpp"
#include "report/headline_table.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"
#include "report/sweep_plots.hpp"
#include "report/templates.hpp"
#include "config/parameters.hpp"

namespace sphwall::report {

namespace fs = std::filesystem;

namespace keys = contract::summary;

namespace {

// The result columns of the variant table: header, summary key, scale, and the scene key the
// value comes from when it is an input shown back (a swept one is already a column of its own).
struct ResultColumn {
  std::string header;
  std::string key;
  double scale;
  std::string scene_key = {};
};

const std::vector<ResultColumn>& result_columns() {
  static const std::vector<ResultColumn> columns{
      {"final u_x [mm]", keys::path(keys::kWall, keys::wall::kFinalDisplacementX), 1e3},
      {"largest |u_x| [mm]", keys::path(keys::kWall, keys::wall::kMaxAbsDisplacementX), 1e3},
      {"final tilt [°]", keys::path(keys::kWall, keys::wall::kFinalTilt), 1.0},
      {"published u_x [mm]",
       keys::path(keys::kPaperComparison, keys::paper::kPaperDisplacementMm), 1.0,
       kReferenceDisplacementKey},
      {"published tilt [°]", keys::path(keys::kPaperComparison, keys::paper::kPaperTiltDeg),
       1.0, kReferenceTiltKey},
      {"soil particles", keys::path(keys::kParticles, keys::particles::kSoil), 1.0},
      {"steps", keys::kSteps, 1.0},
      {"wall time [s]", keys::kWallSeconds, 1.0},
      {"M particle-steps/s", keys::kParticleStepsPerSecond, 1e-6},
  };
  return columns;
}

std::string axis_label(const nlohmann::json& dimension, const ParameterTable& params) {
  const std::string key = dimension.value("key", std::string());
  const std::string label = dimension.value("label", key);
  const ParamSpec* spec = params.find(key);
  return spec && spec->unit != "-" ? label + " [" + spec->unit + "]" : label;
}

// The sweep's first table: each variant's headline figures (its final displacement and tilt,
// when it came to rest, its design checks' factors and verdict, the paper's figure and the
// ratio), every number traced to the variant's summary.json; a column only where some variant
// has it.
mstch::node headline_table(const std::vector<SweepRun>& runs) {
  namespace design = keys::design;
  namespace paper = keys::paper;
  const std::string wall = keys::kWall, checks = keys::kDesignChecks;
  const std::string published = keys::kPaperComparison;
  HeadlineTable t({{"variant", "variant"},
                   {"status", "status"},
                   {keys::path(wall, keys::wall::kFinalDisplacementX), "final u_x [mm]"},
                   {keys::path(wall, keys::wall::kFinalTilt), "final tilt [°]"},
                   {keys::path(wall, keys::wall::kRestTime), "at rest from [s]"},
                   {keys::path(checks, design::kSlidingFactor), "F_s"},
                   {keys::path(checks, design::kOverturningFactor), "F_t"},
                   {"checks", "checks"},
                   {keys::path(published, paper::kPaperDisplacementMm), "published u_x [mm]"},
                   {keys::path(published, paper::kDisplacementRatio), "u_x / published"}});
  for (const SweepRun& run : runs) {
    const bool ran = !run.summary.is_null();
    t.add_row(run.name, ran ? run.name + "/" + contract::kReport : std::string());
    const std::string status = ran ? text_at(run.summary, keys::kStatus, "unknown") : "not run";
    t.text("status", status, status == keys::status::kCompleted ? "status ok" : "status failed");
    if (!ran) continue;
    const std::string source = run.name + "/" + contract::kSummary;
    const auto number = [&](const std::string& key, double scale, int digits) {
      if (const auto v = number_at(run.summary, key)) t.number(key, *v, {source, key}, scale, digits);
    };
    number(keys::path(wall, keys::wall::kFinalDisplacementX), 1e3, 4);
    number(keys::path(wall, keys::wall::kFinalTilt), 1.0, 3);
    number(keys::path(wall, keys::wall::kRestTime), 1.0, 3);
    for (const char* factor : {design::kSlidingFactor, design::kOverturningFactor}) {
      const std::string key = keys::path(checks, factor);
      if (number_at(run.summary, key)) {
        number(key, 1.0, 3);
      } else if (text_at(run.summary, key) == "inf") {
        t.text(key, "∞");
      }
    }
    // The verdict of the two checks by their pass flags.
    std::vector<std::string> failing;
    bool judged = false;
    for (const auto& [pass, name] : {std::pair{design::kSlidingPass, "sliding"},
                                     std::pair{design::kOverturningPass, "overturning"}}) {
      const nlohmann::json* flag = find_path(run.summary, keys::path(checks, pass));
      if (flag == nullptr || !flag->is_boolean()) continue;
      judged = true;
      if (!flag->get<bool>()) failing.push_back(name);
    }
    if (judged) {
      t.text("checks",
             failing.empty() ? "pass"
                             : (failing.size() == 2 ? "sliding and overturning" : failing[0]) +
                                   " fail" + (failing.size() == 2 ? "" : "s"),
             failing.empty() ? "verdict pass" : "verdict fail");
    }
    number(keys::path(published, paper::kPaperDisplacementMm), 1.0, 3);
    number(keys::path(published, paper::kDisplacementRatio), 1.0, 3);
  }
  return t.context();
}

std::string sweep_outcome(const std::vector<SweepRun>& runs) {
  std::size_t finished = 0, failed = 0, missing = 0;
  for (const auto& r : runs) {
    if (r.summary.is_null()) ++missing;
    else if (text_at(r.summary, keys::kStatus) == keys::status::kCompleted) ++finished;
    else ++failed;
  }
  std::string text = fmt::format("{} of {} variants completed", finished, runs.size());
  if (failed) text += fmt::format(", {} stopped with a failure", failed);
  if (missing) text += fmt::format(", {} not run yet", missing);
  text += ".";
  // The spread of the wall's response over the variants, where they have a wall.
  std::optional<std::pair<double, std::string>> low, high;
  const std::string final_x = keys::path(keys::kWall, keys::wall::kFinalDisplacementX);
  for (const auto& r : runs) {
    const auto v = r.summary.is_null() ? std::nullopt : number_at(r.summary, final_x);
    if (!v) continue;
    if (!low || *v < low->first) low = {{*v, r.name}};
    if (!high || *v > high->first) high = {{*v, r.name}};
  }
  if (low && high) {
    text += fmt::format(" Final wall displacement ranges from {} mm ({}) to {} mm ({}).",
                        format_significant(low->first * 1e3, 3), low->second,
                        format_significant(high->first * 1e3, 3), high->second);
  }
  return text;
}

}  // namespace

fs::path write_sweep_report(const fs::path& folder) {
  const nlohmann::json manifest = read_json_file((folder / contract::kSweepManifest).string());
  const nlohmann::json& dims = manifest.at("dimensions");
  const nlohmann::json& variants = manifest.at("variants");
  std::optional<std::size_t> against;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (manifest["plot_against"].is_string() && dims[k].value("key", "") == manifest["plot_against"])
      against = k;
  }

  std::vector<SweepRun> runs;
  for (const auto& v : variants) {
    SweepRun run{v.at("name").get<std::string>(), folder / v.at("name").get<std::string>(),
                 nullptr, std::nullopt};
    if (fs::exists(run.folder / contract::kSummary)) {
      run.summary = read_json_file((run.folder / contract::kSummary).string());
    }
    if (against && v.at("values")[*against].is_number()) {
      run.swept_value = v.at("values")[*against].get<double>();
    }
    runs.push_back(std::move(run));
  }
  const std::string title = manifest.value("title", folder.filename().string());
  const ParameterTable params = scene_parameter_table();  // for the units of the swept keys
  const auto figures =
      write_sweep_plots(runs, against ? axis_label(dims[*against], params) : "", folder);

  mstch::array plot_list;
  for (const auto& f : figures) plot_list.push_back(mstch::map{{"src", f.src}, {"title", f.title}});
  mstch::array dimension_list;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    dimension_list.push_back(mstch::map{{"key", dims[k].value("key", std::string())},
                                        {"label", axis_label(dims[k], params)},
                                        {"column", fmt::format("values.{}", k)},
                                        {"last", k + 1 == dims.size()}});
  }
  // Only the columns some variant has a value for (a sweep without a wall has no wall columns).
  std::vector<ResultColumn> shown;
  for (const auto& c : result_columns()) {
    bool swept = false;
    for (const auto& d : dims) swept = swept || (!c.scene_key.empty() && d.value("key", "") == c.scene_key);
    if (swept) continue;  // its value is the dimension's column already
    for (const auto& run : runs) {
      if (!run.summary.is_null() && number_at(run.summary, c.key)) {
        shown.push_back(c);
        break;
      }
    }
  }
  mstch::array columns;
  for (const auto& c : shown) columns.push_back(mstch::map{{"header", c.header}, {"key", c.key}});

  mstch::array rows;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& run = runs[i];
    mstch::array values;
    const auto& given = variants[i].at("values");
    for (std::size_t k = 0; k < given.size(); ++k) {
      if (given[k].is_number()) {
        values.push_back(mstch::map{
            {"number", number_cell(given[k].get<double>(),
                                   {contract::kSweepManifest,
                                    fmt::format("variants.{}.values.{}", i, k)})}});
      } else {
        values.push_back(mstch::map{{"text", given[k].get<std::string>()},
                                    {"column", fmt::format("values.{}", k)}});
      }
    }
    mstch::array cells;
    const std::string source = run.name + "/" + contract::kSummary;
    for (const auto& c : shown) {
      const auto v = run.summary.is_null() ? std::nullopt : number_at(run.summary, c.key);
      cells.push_back(v ? mstch::map{{"cell", number_cell(*v, {source, c.key}, c.scale)}}
                        : mstch::map{{"cell", false}, {"key", c.key}});
    }
    const std::string status =
        run.summary.is_null() ? "not run" : text_at(run.summary, keys::kStatus, "unknown");
    mstch::map row{{"name", run.name},
                   {"values", values},
                   {"status", status},
                   {"status_class",
                    std::string(status == keys::status::kCompleted ? "ok" : "failed")},
                   {"cells", cells}};
    if (!run.summary.is_null()) {
      write_case_report(run.folder,
                        ParentLink{std::string("../") + contract::kReport, "Sweep: " + title});
      row["report"] = mstch::map{{"href", run.name + "/" + contract::kReport}};
    }
    rows.push_back(std::move(row));
  }

  mstch::map page{
      {"title", title},
      {"description", manifest.value("description", std::string())},
      {"sweep_file", fs::path(manifest.value("sweep_file", std::string())).filename().string()},
      {"combine", manifest.value("combine", std::string("product"))},
      {"variant_count", std::to_string(runs.size())},
      {"dimensions", dimension_list},
      {"headline", headline_table(runs)},
      {"outcome", sweep_outcome(runs)},
      {"plots", plot_list},
      {"columns", columns},
      {"variants", rows},
      {"logs", fs::exists(folder / contract::kLogsFolder)},
  };
  return write_report_page(folder, "sweep", page);
}

}  // namespace sphwall::report
