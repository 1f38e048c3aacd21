#include "report/fos_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "contract/run_folder.hpp"
#include "core/atomic_file.hpp"
#include "model/terms/artificial_stress.hpp"
#include "model/terms/soil_pair_passes.hpp"
#include "render/chart/line_chart.hpp"
#include "render/frame/run_frame_drawing.hpp"
#include "render/input_error.hpp"
#include "report/case_report.hpp"
#include "report/figures_module.hpp"
#include "report/headline_table.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"
#include "report/soil_strength_text.hpp"
#include "report/templates.hpp"

namespace sphwall::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

namespace fos = contract::fos;
namespace summary = contract::summary;
namespace reduction = contract::summary::reduction;

constexpr render::ImageSize kCurveSize{1200, 750};
constexpr int kFactorDigits = 5;  // F to 1e-4 below 10: the trials' resolution

struct Trial {
  std::size_t index;  // in fos.json's trials
  json record;        // that entry
  json summary;       // its summary.json, null when absent
  std::string folder;
};

std::optional<bool> failed(const Trial& t) {
  const json& f = t.record[fos::trial::kFailed];
  return f.is_boolean() ? std::optional<bool>(f.get<bool>()) : std::nullopt;
}

std::string trial_key(const Trial& t, const char* key) {
  return fmt::format("{}.{}.{}", fos::kTrials, t.index, key);
}

mstch::map factor_cell(double value, const std::string& key, const std::string& column) {
  return in_column(number_cell(value, {contract::kFosManifest, key}, 1.0, kFactorDigits), column);
}

// A cell of the trial table: the number at `key` of `source`, or a dash.
mstch::map cell_or_dash(const json& doc, const std::string& source, const std::string& key,
                        double scale, const std::string& column) {
  if (const auto v = doc.is_null() ? std::nullopt : number_at(doc, key)) {
    return mstch::map{{"cell", in_column(number_cell(*v, {source, key}, scale), column)}};
  }
  return mstch::map{{"cell", false}, {"text", std::string("—")}, {"column", column}};
}

// A table row of a factor of fos.json: a number, "inf" (no denominator) or absent.
// `digits`: kFactorDigits for a strength-reduction factor, to the trials' resolution.
mstch::map factor_row(const json& manifest, const std::string& label, const std::string& key,
                      const std::string& unit, int digits = 4) {
  const json* node = find_path(manifest, key);
  if (node && node->is_number()) {
    mstch::map cell = in_column(
        number_cell(node->get<double>(), {contract::kFosManifest, key}, 1.0, digits), "value");
    return mstch::map{{"label", label}, {"unit", unit}, {"cell", cell}};
  }
  const std::string text = node && node->is_string() && node->get<std::string>() == "inf"
                               ? "∞ (nothing drives it)"
                               : "—";
  return mstch::map{{"label", label}, {"unit", unit}, {"cell", false}, {"text", text}};
}

// The criterion as the scene's [fos] table declares it, from the first trial that reports it.
mstch::node criterion(const std::vector<Trial>& trials) {
  for (const auto& t : trials) {
    if (t.summary.is_null() || !t.summary.contains(summary::kStrengthReduction)) continue;
    const json& sr = t.summary[summary::kStrengthReduction];
    const std::string source = t.folder + "/" + contract::kSummary;
    auto row = [&](const std::string& label, const char* key, const std::string& unit,
                   double scale) -> mstch::node {
      const std::string path = summary::path(summary::kStrengthReduction, key);
      const auto v = number_at(t.summary, path);
      if (!v)
        return mstch::map{
            {"label", label}, {"unit", unit}, {"cell", false}, {"text", std::string("—")}};
      return number_row(label, unit, *v, {source, path}, scale);
    };
    mstch::array rows{
        row("strength reduced from t_r", reduction::kReduceTime, "s", 1.0),
        row("full reduction reached after", reduction::kRampTime, "s", 1.0),
        row("final window judged", reduction::kWindow, "s", 1.0),
        row("monitor growth allowed in the window", reduction::kGrowthLimit, "mm", 1e3),
        row("monitor displacement allowed since t_r (0: no limit)", reduction::kDisplacementLimit,
            "mm", 1e3),
        row("wall sliding limit |Δx|", reduction::kWallSlidingLimit, "mm", 1e3),
        row("wall tilt limit |Δθ|", reduction::kWallTiltLimit, "°", 1.0),
    };
    std::string materials;
    for (const auto& m : sr.value(reduction::kMaterials, json::array())) {
      if (m.is_string()) materials += (materials.empty() ? "" : ", ") + m.get<std::string>();
    }
    std::string effects;
    mstch::node artificial_stress = false;
    for (const auto& e : t.summary.value(summary::kEffects, json::array())) {
      const std::string name = e.value(summary::effect::kName, std::string());
      effects += (effects.empty() ? "" : ", ") + name;
      // Its own pass, or a term of the forces pass (soil_pair_passes.hpp).
      if (const auto reason = term_reason(name, e.value(summary::effect::kReason, std::string()),
                                          ArtificialStress::kName)) {
        artificial_stress = *reason;
      }
    }
    return mstch::map{
        {"table", mstch::map{{"rows", rows}}},
        {"source", source},
        {"effects", effects},
        {"artificial_stress", artificial_stress},
        {"materials", materials.empty() ? std::string("the scene's soils") : materials}};
  }
  return false;
}

// A cell of the accuracy table: fos.json's number at `key`, or a dash.
mstch::map manifest_cell(const json& manifest, const std::string& key, double scale,
                         const std::string& column, int digits = 4) {
  const json* node = find_path(manifest, key);
  if (node && node->is_number()) {
    return mstch::map{{"cell", in_column(number_cell(node->get<double>(),
                                                     {contract::kFosManifest, key}, scale, digits),
                                         column)}};
  }
  return mstch::map{{"cell", false}, {"text", std::string("—")}, {"column", column}};
}

// What the factor's accuracy costs: this search beside the same one at a coarser dx
// (DIR/coarser/), and in words how far the factor moved and how much longer the finer took.
mstch::node accuracy_cost(const json& manifest) {
  const json& coarser = manifest.value(fos::kCoarser, json(nullptr));
  if (!coarser.is_object()) return false;
  namespace c = fos::coarser;
  const std::string k = std::string(fos::kCoarser) + ".";
  auto row = [&](const std::string& label, const std::string& dx, const std::string& fos_key,
                 const std::string& width, const std::string& seconds, std::string count) {
    return mstch::map{
        {"label", label},
        {"cells", mstch::array{manifest_cell(manifest, dx, 1.0, "dx"),
                               manifest_cell(manifest, fos_key, 1.0, "fos", kFactorDigits),
                               manifest_cell(manifest, width, 1.0, "width"),
                               mstch::map{{"cell", false},
                                          {"text", std::move(count)},
                                          {"column", std::string("trials")}},
                               manifest_cell(manifest, seconds, 1.0, "seconds")}}};
  };
  const std::size_t trials = manifest.value(fos::kTrials, json::array()).size();
  mstch::array rows{
      row("this search", fos::kDx, fos::kFos,
          std::string(fos::kBracket) + "." + fos::bracket::kWidth, fos::kTotalWallSeconds,
          std::to_string(trials)),
      row(std::string("coarser (") + coarser.value(c::kStatus, std::string("not run")) + ")",
          k + c::kDx, k + c::kFos, k + c::kBracketWidth, k + c::kTotalWallSeconds,
          std::to_string(coarser.value(c::kTrialCount, 0)))};
  std::string summary;
  const json fine = manifest.value(fos::kFos, json(nullptr));
  const json coarse = coarser.value(c::kFos, json(nullptr));
  const json fine_s = manifest.value(fos::kTotalWallSeconds, json(nullptr));
  const json coarse_s = coarser.value(c::kTotalWallSeconds, json(nullptr));
  if (fine.is_number() && coarse.is_number() && coarse.get<double>() > 0.0) {
    const double f = fine.get<double>(), fc = coarse.get<double>();
    summary = fmt::format(
        "From dx = {:.4g} m to {:.4g} m the factor moved by {:+.4f} ({:+.1f} %), against a "
        "bracket of {:.4f} at the finer dx",
        coarser.value(c::kDx, 0.0), manifest.value(fos::kDx, 0.0), f - fc, 100.0 * (f - fc) / fc,
        find_path(manifest, std::string(fos::kBracket) + "." + fos::bracket::kWidth)
            ->get<double>());
    if (fine_s.is_number() && coarse_s.is_number() && coarse_s.get<double>() > 0.0) {
      summary += fmt::format("; the finer search took {:.1f} times as long",
                             fine_s.get<double>() / coarse_s.get<double>());
    }
    summary += ".";
  } else {
    summary = "The coarser search has no factor (" +
              coarser.value(c::kStatus, std::string("not run")) +
              "), so the factor's change with dx is not known.";
  }
  return mstch::map{{"rows", rows},
                    {"summary", summary},
                    {"folder", coarser.value(c::kFolder, std::string("coarser"))}};
}

// The monitored displacement at the end of each trial against its F; the failing trials marked.
mstch::node curve_plot(const std::vector<Trial>& trials, const fs::path& folder) {
  render::LineChart chart;
  chart.title = "Monitored displacement against the strength-reduction factor";
  chart.x_title = "F (c / F, tan(phi) / F)";  // the plots' font has no Greek letters
  chart.y_title = "monitor displacement [mm]";
  chart.point_markers = true;
  chart.label = "every trial";
  chart.reference_label = "failed";
  std::vector<std::pair<double, double>> points;
  for (const auto& t : trials) {
    const json& d = t.record[fos::trial::kMonitorDisplacement];
    if (!d.is_number() || !failed(t)) continue;
    const double f = t.record[fos::trial::kFactor].get<double>();
    points.emplace_back(f, d.get<double>() * 1e3);
    if (*failed(t)) chart.reference.emplace_back(f, d.get<double>() * 1e3);
  }
  if (points.empty()) return false;
  std::sort(points.begin(), points.end());
  for (const auto& [x, y] : points) {
    chart.x.push_back(x);
    chart.y.push_back(y);
  }
  fs::create_directories(folder / contract::kPlotsFolder);
  FiguresModule()->plot(chart, kCurveSize,
                        folder / contract::kPlotsFolder / contract::kFosCurvePlot);
  return mstch::map{{"src", std::string(contract::kPlotsFolder) + "/" + contract::kFosCurvePlot}};
}

// The last rendered frame of the smallest failing trial, if it has frames.
mstch::node failing_frame(const std::vector<Trial>& trials, const fs::path& folder) {
  const Trial* first = nullptr;
  for (const auto& t : trials) {
    if (failed(t).value_or(false) &&
        (!first || t.record[fos::trial::kFactor] < first->record[fos::trial::kFactor])) {
      first = &t;
    }
  }
  if (!first) return false;
  const fs::path frames = folder / first->folder / contract::kFramesFolder;
  std::string last;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(frames, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && name.ends_with(".png") && name > last) last = name;
  }
  const double f = first->record[fos::trial::kFactor].get<double>();
  mstch::map out{{"factor", fmt::format("{:.4f}", f)},
                 {"decision", first->record[fos::trial::kDecision].is_string()
                                  ? first->record[fos::trial::kDecision].get<std::string>()
                                  : std::string()}};
  if (!last.empty()) {
    out["src"] = first->folder + "/" + contract::kFramesFolder + "/" + last;
  }
  // The slip surface (docs/method.md §24): its last frame drawn again in the plastic strain.
  try {
    FiguresModule()->draw_run_frame(
        folder / first->folder, render::RunFrameDrawing{},
        folder / contract::kPlotsFolder / contract::kFosSlipSurfacePlot);
    out["slip_surface"] = std::string(contract::kPlotsFolder) + "/" + contract::kFosSlipSurfacePlot;
  } catch (const render::InputError&) {
    // A trial folder without frames: the report says so below.
  }
  return out;
}

std::string status_class(const std::string& status) {
  return status == fos::status::kFound ? "ok" : "failed";
}

// The search's first table: the factor found and its bracket, the same search at a coarser dx,
// and the limit-equilibrium factors of the scene beside it; every number fos.json's, a row only
// where it has one.
mstch::node headline_table(const json& manifest) {
  HeadlineTable t({{"figure", "figure"}, {"value", "value"}, {"verdict", "verdict"}});
  const auto row = [&](const std::string& label, const std::string& key) {
    const json* node = find_path(manifest, key);
    if (node == nullptr || !node->is_number()) return false;
    t.add_row(label);
    t.number("value", node->get<double>(), {contract::kFosManifest, key}, 1.0, kFactorDigits);
    return true;
  };
  const std::string status = manifest.value(fos::kStatus, std::string("unknown"));
  if (row("factor of safety F (the bracket's middle)", fos::kFos)) {
    t.text("verdict", status, status == fos::status::kFound ? "verdict pass" : "verdict fail");
  }
  row("largest F that stood", summary::path(fos::kBracket, fos::bracket::kStanding));
  row("smallest F above it that failed", summary::path(fos::kBracket, fos::bracket::kFailing));
  row("the bracket's width", summary::path(fos::kBracket, fos::bracket::kWidth));
  row("the trials' dx [m]", fos::kDx);
  const std::string coarser = std::string(fos::kCoarser) + ".";
  if (row("F of the same search at a coarser dx", coarser + fos::coarser::kFos)) {
    t.text("verdict", text_at(manifest, coarser + fos::coarser::kStatus));
  }
  row("its dx [m]", coarser + fos::coarser::kDx);
  const std::string le = std::string(fos::kLimitEquilibrium) + ".";
  if (row("slope F_slope by limit equilibrium", le + fos::limit::kSlopeFactor)) {
    const double f = number_at(manifest, le + fos::limit::kSlopeFactor).value_or(0.0);
    t.text("verdict", f >= 1.0 ? "stands" : "fails", f >= 1.0 ? "verdict pass" : "verdict fail");
  }
  row("sliding F_s by limit equilibrium", le + fos::limit::kSlidingFactor);
  row("overturning F_t by limit equilibrium", le + fos::limit::kOverturningFactor);
  return t.context();
}

}  // namespace

fs::path write_fos_report(const fs::path& folder) {
  const json manifest = read_json_file((folder / contract::kFosManifest).string());
  std::vector<Trial> trials;
  for (std::size_t i = 0; i < manifest.at(fos::kTrials).size(); ++i) {
    const json& record = manifest[fos::kTrials][i];
    Trial t{i, record, nullptr, record.at(fos::trial::kFolder).get<std::string>()};
    if (fs::exists(folder / t.folder / contract::kSummary)) {
      t.summary = read_json_file((folder / t.folder / contract::kSummary).string());
    }
    trials.push_back(std::move(t));
  }
  // Shown in the order of F; each keeps its index into fos.json's trials.
  std::stable_sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) {
    return a.record[fos::trial::kFactor].get<double>() <
           b.record[fos::trial::kFactor].get<double>();
  });
  const std::string scene = manifest.value(fos::kScene, std::string());
  std::string title = fs::path(scene).stem().string();
  for (const auto& t : trials) {
    if (!t.summary.is_null() && !text_at(t.summary, summary::kTitle).empty()) {
      title = text_at(t.summary, summary::kTitle);
      break;
    }
  }

  mstch::array result{
      factor_row(manifest, "factor of safety F (the bracket's middle)", fos::kFos, "-",
                 kFactorDigits),
      factor_row(manifest, "largest standing F",
                 summary::path(fos::kBracket, fos::bracket::kStanding), "-", kFactorDigits),
      factor_row(manifest, "smallest failing F above it",
                 summary::path(fos::kBracket, fos::bracket::kFailing), "-", kFactorDigits),
      factor_row(manifest, "bracket width", summary::path(fos::kBracket, fos::bracket::kWidth), "-",
                 kFactorDigits),
      factor_row(manifest, "tolerance", fos::kTolerance, "-", kFactorDigits),
      factor_row(manifest, "range F_lo", std::string(fos::kRange) + ".0", "-", kFactorDigits),
      factor_row(manifest, "range F_hi", std::string(fos::kRange) + ".1", "-", kFactorDigits),
  };
  const std::string le = fos::kLimitEquilibrium;
  mstch::node limit = false;
  if (manifest.contains(le) && manifest[le].is_object()) {
    const std::string method = text_at(manifest, le + "." + fos::limit::kSlopeMethod);
    limit = mstch::map{
        {"table",
         mstch::map{
             {"rows",
              mstch::array{
                  factor_row(manifest, "sliding F_s", le + "." + fos::limit::kSlidingFactor, "-"),
                  factor_row(manifest, "overturning F_t", le + "." + fos::limit::kOverturningFactor,
                             "-"),
                  factor_row(manifest,
                             "slope F_slope" + (method.empty() ? "" : " (" + method + ")"),
                             le + "." + fos::limit::kSlopeFactor, "-"),
                  factor_row(manifest, "design gravity", le + "." + fos::limit::kDesignGravity,
                             "m/s²"),
              }}}},
        {"status", text_at(manifest, le + "." + fos::limit::kStatus, "not computed")},
        {"strength", manifest[le].contains(fos::limit::kSoilStrength)
                         ? soil_strength_sentence(manifest[le][fos::limit::kSoilStrength])
                         : std::string("—")},
        {"source", text_at(manifest, le + "." + fos::limit::kSource)}};
  }

  const ParentLink back{"../../" + std::string(contract::kReport), "Strength reduction: " + title};
  mstch::array rows, decisions;
  for (const auto& t : trials) {
    const json& r = t.record;
    const std::string summary_file = t.folder + "/" + contract::kSummary;
    const auto verdict = failed(t);
    mstch::array cells{
        cell_or_dash(manifest, contract::kFosManifest, trial_key(t, fos::trial::kRound), 1.0,
                     "round"),
        mstch::map{{"cell", false},
                   {"text", std::string(!verdict   ? "no verdict"
                                        : *verdict ? "failed"
                                                   : "stands")},
                   {"column", std::string("failed")}},
        mstch::map{{"cell", false},
                   {"text", r[fos::trial::kDecidedBy].is_string()
                                ? r[fos::trial::kDecidedBy].get<std::string>()
                                : std::string("—")},
                   {"column", std::string("decided_by")}},
        cell_or_dash(manifest, contract::kFosManifest,
                     trial_key(t, fos::trial::kMonitorDisplacement), 1e3, "monitor_displacement"),
        cell_or_dash(manifest, contract::kFosManifest, trial_key(t, fos::trial::kMonitorGrowth),
                     1e3, "monitor_growth"),
        cell_or_dash(t.summary, summary_file,
                     summary::path(summary::kStrengthReduction, reduction::kWallDisplacement), 1e3,
                     "wall_displacement"),
        cell_or_dash(t.summary, summary_file,
                     summary::path(summary::kStrengthReduction, reduction::kWallTilt), 1.0,
                     "wall_tilt"),
        cell_or_dash(manifest, contract::kFosManifest, trial_key(t, fos::trial::kWallSeconds), 1.0,
                     "wall_seconds"),
    };
    mstch::map row{{"factor", factor_cell(r.at(fos::trial::kFactor).get<double>(),
                                          trial_key(t, fos::trial::kFactor), "factor")},
                   {"cells", cells},
                   {"folder", fs::path(t.folder).filename().string()},
                   {"status", r.value(fos::trial::kStatus, std::string("not run"))}};
    // The trial's own report, rewritten with a link back here (a run folder with its scene).
    if (!t.summary.is_null() && fs::exists(folder / t.folder / contract::kResolvedScene)) {
      try {
        write_case_report(folder / t.folder, back);
        row["report"] = mstch::map{{"href", t.folder + "/" + contract::kReport}};
      } catch (const std::runtime_error&) {
        // A trial folder the case report cannot read: listed without a link.
      }
    }
    rows.push_back(std::move(row));
    if (r[fos::trial::kDecision].is_string()) {
      decisions.push_back(
          mstch::map{{"factor", fmt::format("{:.4f}", r[fos::trial::kFactor].get<double>())},
                     {"decided_by", r[fos::trial::kDecidedBy].is_string()
                                        ? r[fos::trial::kDecidedBy].get<std::string>()
                                        : std::string("—")},
                     {"decision", r[fos::trial::kDecision].get<std::string>()}});
    }
  }

  const std::size_t rounds = manifest.value(fos::kRounds, json::array()).size();
  const std::string status = manifest.value(fos::kStatus, std::string("unknown"));
  mstch::array cost{
      factor_row(manifest, "total wall time of the trials", fos::kTotalWallSeconds, "s"),
  };
  if (!trials.empty()) {
    cost.push_back(mstch::map{{"label", std::string("trials run")},
                              {"unit", std::string("-")},
                              {"cell", false},
                              {"text", fmt::format("{} in {} rounds", trials.size(), rounds)}});
  }
  mstch::map page{
      {"title", title},
      {"scene", fs::path(scene).filename().string()},
      {"trial_count", std::to_string(trials.size())},
      {"round_count", std::to_string(rounds)},
      {"status", status},
      {"status_class", status_class(status)},
      {"headline", headline_table(manifest)},
      {"conclusion", manifest.value(fos::kConclusion, std::string())},
      {"non_monotonic", manifest[fos::kNonMonotonicText].is_string()
                            ? mstch::node(manifest[fos::kNonMonotonicText].get<std::string>())
                            : mstch::node(false)},
      {"result", mstch::map{{"rows", result}}},
      {"limit", limit},
      {"criterion", criterion(trials)},
      {"plot", curve_plot(trials, folder)},
      {"frame", failing_frame(trials, folder)},
      {"trials", rows},
      {"decisions", decisions},
      {"cost", mstch::map{{"rows", cost}}},
      {"accuracy", accuracy_cost(manifest)},
      {"logs", fs::exists(folder / contract::kLogsFolder)},
  };
  return write_report_page(folder, "fos", page);
}

}  // namespace sphwall::report
