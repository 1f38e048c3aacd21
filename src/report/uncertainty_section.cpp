#include "report/uncertainty_section.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <optional>
#include <vector>

#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"
#include "report/figure_style.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"

namespace sphwall::report {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;

namespace {

using nlohmann::json;
namespace keys = contract::study;
namespace un = keys::uncertainty;
namespace kinds = keys::uncertainty::kind;
namespace next = keys::next_halving;

// The spread over the ensemble's seeds, when it has one of `quantity`.
std::optional<double> seeds_spread(const json& study, const std::string& quantity) {
  return number_at(study, ensemble_std_key(quantity));
}

// The columns: header, column name.
const std::pair<const char*, const char*> kColumns[] = {{"quantity", "quantity"},
                                                        {"finest run", "finest"},
                                                        {"convergence", un::kKind},
                                                        {"order p", un::kObservedOrder},
                                                        {"extrapolated", un::kExtrapolatedValue},
                                                        {"U", un::kUncertainty},
                                                        {"band from", un::kBandLow},
                                                        {"band to", un::kBandHigh},
                                                        {"GCI fine [%]", un::kGciFine},
                                                        {"std over seeds", "seeds_std"},
                                                        {"dominant", "dominant"},
                                                        {"next halving [s]", next::kWallSeconds},
                                                        {"error it removes", next::kErrorRemoved}};

// Which error bar is the larger, in words; empty when one is missing.
std::string dominant(std::optional<double> discretisation, std::optional<double> seeds) {
  if (!discretisation || !seeds) return "";
  return *discretisation > *seeds ? "discretisation" : "seeds";
}

// The first letter in upper case: a clause that begins a sentence.
std::string capitalised(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

}  // namespace

std::optional<std::string> quantity_fit_path(const json& study, const std::string& quantity,
                                             bool time_step) {
  if (time_step) {
    const std::string path =
        std::string(keys::kTimeStep) + "." + keys::time_step::kQuantities + "." + quantity + ".";
    return find_path(study, path + keys::fit::kUncertainty) ? std::optional(path) : std::nullopt;
  }
  const auto variants = study.value(keys::kVariants, json::array());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    if (variants[v].value(variant_keys::kName, std::string()) != variant_keys::kBaseline) continue;
    const std::string path =
        fmt::format("{}.{}.{}.{}.", keys::kVariants, v, keys::kConvergence, quantity);
    return find_path(study, path + keys::fit::kUncertainty) ? std::optional(path) : std::nullopt;
  }
  return std::nullopt;
}

std::string reference_run_note(const json& run) {
  namespace ref = run_keys::reference;
  const json* from = find_path(run, run_keys::kReference);
  if (from == nullptr || !from->is_object()) return "";
  const std::string not_counted =
      from->value(ref::kSceneMatches, false)
          ? ""
          : "; not counted: its scene differs at " +
                from->value(ref::kFirstDifference, std::string());
  return fmt::format(" (carried in, not run by this study: build {}, {}{})",
                     from->value(ref::kBuild, std::string("unknown")),
                     from->value(ref::kDate, std::string("undated")), not_counted);
}

std::vector<json> carried_in_runs(const json& study) {
  std::vector<json> runs;
  for (const auto& variant : study.value(keys::kVariants, json::array())) {
    if (variant.value(variant_keys::kName, std::string()) != variant_keys::kBaseline) continue;
    for (const auto& run : variant.value(variant_keys::kRuns, json::array())) {
      if (run.contains(run_keys::kReference)) runs.push_back(run);
    }
  }
  return runs;
}

std::string reference_runs_sentence(const json& study) {
  const std::vector<json> runs = carried_in_runs(study);
  if (runs.empty()) return "";
  std::string text = runs.size() == 1 ? "The run at " : "The runs at ";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    text += fmt::format("{}dx = {} mm{}", k ? "; " : "",
                        format_significant(runs[k].value(run_keys::kDx, 0.0) * 1e3, 4),
                        reference_run_note(runs[k]));
  }
  return text + (runs.size() == 1 ? " was" : " were") +
         " carried into the refinement from a finished run (sphwall study --reference-run): "
         "where its scene is this study's at its dx it counts as if this study had run it, with "
         "the physics of the build named.";
}

std::string ensemble_std_key(const std::string& quantity) {
  return std::string(keys::kEnsemble) + "." + keys::ensemble::kStatistics + "." + quantity + "." +
         keys::ensemble::statistics::kStd;
}

std::string ensemble_measured_at(const json& study) {
  const json* block = find_path(study, keys::kEnsemble);
  if (block == nullptr || !block->is_object()) return "";
  namespace e = keys::ensemble;
  const auto dx = number_at(*block, e::kDx);
  return fmt::format("{} seeds at dx = {} mm, each soil lattice moved by up to {} dx",
                     block->value(e::kCount, 0),
                     dx ? format_significant(*dx * 1e3, 4) : std::string("—"),
                     fmt::format("{:g}", block->value(e::kAmplitude, 0.0)));
}

std::string uncertainty_sentence(const json& study, const std::string& quantity, bool time_step) {
  const auto path = quantity_fit_path(study, quantity, time_step);
  if (!path) return "";
  const json& u = *find_path(study, *path + keys::fit::kUncertainty);
  const FigureStyle style = quantity_style(quantity);
  const auto shown = [&](std::optional<double> v, int digits = 3) {
    return v ? with_unit(format_significant(*v * style.scale, digits), style.unit) : "—";
  };
  const auto at = [&](const char* key) { return number_at(u, key); };
  const std::string kind = u.value(un::kKind, std::string());
  const auto spacings = u.value(un::kSpacings, std::vector<double>());
  const auto values = u.value(un::kValues, std::vector<double>());
  const std::string over = time_step ? "the Courant number" : "dx";
  const auto spacing = [&](double h) {
    return time_step ? format_significant(h, 3) : format_significant(h * 1e3, 3) + " mm";
  };
  std::string range;
  if (!spacings.empty()) {
    range = spacings.size() == 1 ? spacing(spacings[0])
                                 : spacing(spacings.back()) + " to " + spacing(spacings.front());
  }
  if (kind == kinds::kTooFew) {
    return fmt::format(
        "{}: a discretisation uncertainty needs three resolutions. This study ran {} ({} {}), so "
        "the figure has none. A third, finer run would give it.",
        style.label, spacings.size(), over, range);
  }
  // One thing a sentence: the value and its error bar over the spacing, how the series
  // behaves, the spread over the seeds, the next halving.
  std::vector<std::string> sentences;
  const std::optional<double> finest =
      values.empty() ? std::nullopt : std::optional<double>(values.front());
  const auto U = at(un::kUncertainty);
  if (kind == kinds::kMonotone) {
    sentences.push_back(fmt::format("{}: {} ± {} from the discretisation over {} {}.", style.label,
                                    shown(finest, 4), shown(U), over, range));
    const double order = *at(un::kObservedOrder);
    const std::string gci = format_significant(100.0 * at(un::kGciFine).value_or(NAN), 2);
    if (order >= 1.0) {
      sentences.push_back(
          fmt::format("It converges monotonically (observed order {}, extrapolated {}, GCI {} %).",
                      format_significant(order, 3), shown(at(un::kExtrapolatedValue), 4), gci));
    } else {
      // Below first order the steps barely shrink (ratio 2^−p per halving, eq. 27.5): the
      // three runs are not yet where the error falls as a power of dx, and the GCI is large.
      sentences.push_back(fmt::format(
          "It changes monotonically but converges slowly: the finer halving moves it {} times as "
          "much as the coarser (observed order {}, below 1), so the three are not yet in the "
          "asymptotic range (extrapolated {}, GCI {} %).",
          format_significant(at(un::kConvergenceRatio).value_or(NAN), 2),
          format_significant(order, 3), shown(at(un::kExtrapolatedValue), 4), gci));
    }
  } else if (kind == kinds::kFinestAgree || kind == kinds::kOscillatory) {
    sentences.push_back(fmt::format("{}: {} ± {} from the discretisation over {} {}.", style.label,
                                    shown(finest, 4), shown(U), over, range));
    sentences.push_back(fmt::format(
        "{}, so the uncertainty is half the band {} to {} (no order, no extrapolation).",
        kind == kinds::kOscillatory ? std::string("It oscillates")
                                    : std::string("The two finest agree exactly and the coarsest "
                                                  "does not"),
        shown(at(un::kBandLow), 4), shown(at(un::kBandHigh), 4)));
  } else if (kind == kinds::kDivergent) {
    sentences.push_back(fmt::format(
        "{}: {}, with no discretisation uncertainty: over {} {} the change grows as the "
        "resolution is refined.",
        style.label, shown(finest, 4), over, range));
    sentences.push_back(
        fmt::format("The three values span {} to {}, which bounds the error from "
                    "below.",
                    shown(at(un::kBandLow), 4), shown(at(un::kBandHigh), 4)));
  } else {
    sentences.push_back(
        fmt::format("{}: {}, unchanged over {} {}: no discretisation error shows "
                    "there.",
                    style.label, shown(finest, 4), over, range));
  }
  if (const auto spread = seeds_spread(study, quantity)) {
    std::string text = fmt::format("Over the ensemble ({}) its standard deviation is {}",
                                   ensemble_measured_at(study), shown(spread));
    if (U && *U > *spread) {
      text += ": the discretisation dominates";
    } else if (U) {
      text += ": the spread over the seeds dominates, so refining further buys nothing";
    }
    sentences.push_back(text + ".");
  } else {
    sentences.push_back("The spread over seeds is not measured (no ensemble).");
  }
  const std::string next_path = *path + keys::fit::kNextHalving + ".";
  if (const auto seconds = number_at(study, next_path + next::kWallSeconds)) {
    const auto half = number_at(study, next_path + next::kSpacing);
    std::string text =
        fmt::format("Halving {} to {} would take about {} s on this machine (the fitted cost law)",
                    over, half ? spacing(*half) : "—", format_significant(*seconds, 2));
    if (const auto removed = number_at(study, next_path + next::kErrorRemoved)) {
      text += fmt::format(" and remove about {} of error.", shown(removed, 2));
    } else if (kind == kinds::kOscillatory || kind == kinds::kDivergent ||
               kind == kinds::kFinestAgree) {
      text += ". Whether the band narrows, only that run can show.";
    } else {
      text += ".";
    }
    sentences.push_back(text);
  }
  std::string text;
  for (const auto& sentence : sentences) text += (text.empty() ? "" : " ") + capitalised(sentence);
  return text;
}

mstch::node uncertainty_table(const json& study, const std::string& source, bool time_step) {
  mstch::array rows, sentences;
  for (const auto& quantity : study.value("quantities", std::vector<std::string>())) {
    const auto path = quantity_fit_path(study, quantity, time_step);
    if (!path) continue;
    const std::string base = *path + keys::fit::kUncertainty + ".";
    const FigureStyle style = quantity_style(quantity);
    mstch::array cells;
    const auto number = [&](const std::string& key, const char* column, double scale, int digits) {
      const auto value = number_at(study, key);
      cells.push_back(
          value
              ? mstch::map{{"cell",
                            in_column(number_cell(*value, {source, key}, scale, digits), column)}}
              : mstch::map{
                    {"cell", false}, {"column", std::string(column)}, {"text", std::string("—")}});
    };
    const auto text = [&](const char* column, const std::string& shown) {
      cells.push_back(mstch::map{
          {"cell", false}, {"column", std::string(column)}, {"text", shown.empty() ? "—" : shown}});
    };
    const std::string kind = text_at(study, base + un::kKind);
    number(base + un::kValues + ".0", "finest", style.scale, 4);
    text(un::kKind, kind == kinds::kTooFew ? "needs three runs" : kind);
    number(base + un::kObservedOrder, un::kObservedOrder, 1.0, 3);
    number(base + un::kExtrapolatedValue, un::kExtrapolatedValue, style.scale, 4);
    number(base + un::kUncertainty, un::kUncertainty, style.scale, 3);
    number(base + un::kBandLow, un::kBandLow, style.scale, 4);
    number(base + un::kBandHigh, un::kBandHigh, style.scale, 4);
    number(base + un::kGciFine, un::kGciFine, 100.0, 3);
    number(ensemble_std_key(quantity), "seeds_std", style.scale, 3);
    text("dominant",
         dominant(number_at(study, base + un::kUncertainty), seeds_spread(study, quantity)));
    const std::string next_base = *path + keys::fit::kNextHalving + ".";
    number(next_base + next::kWallSeconds, next::kWallSeconds, 1.0, 2);
    number(next_base + next::kErrorRemoved, next::kErrorRemoved, style.scale, 2);
    rows.push_back(mstch::map{
        {"label", style.unit == "-" ? style.label : style.label + " [" + style.unit + "]"},
        {"cells", cells}});
    sentences.push_back(mstch::map{{"text", uncertainty_sentence(study, quantity, time_step)}});
  }
  if (rows.empty()) return false;
  mstch::array columns;
  for (const auto& [header, column] : kColumns) {
    columns.push_back(mstch::map{{"header", std::string(header)}, {"column", std::string(column)}});
  }
  const std::string intro =
      time_step
          ? fmt::format(
                "Over the Courant number at dx = {} mm: the same procedure with the time step in "
                "place of the spacing (docs/method.md §27).",
                format_significant(
                    number_at(study, std::string(keys::kTimeStep) + "." + keys::time_step::kDx)
                            .value_or(NAN) *
                        1e3,
                    4))
          : "The discretisation uncertainty of each figure over dx, by the procedure of Celik et "
            "al. 2008 on the three finest runs (docs/method.md §27): U = GCI_fine × |value| for a "
            "monotone series (safety factor 1.25), half the band of the three for an oscillating "
            "one, none for a divergent one. Beside it the standard deviation over the ensemble's "
            "seeds (docs/method.md §26)" +
                (ensemble_measured_at(study).empty()
                     ? std::string(", where the study has an ensemble")
                     : " (" + ensemble_measured_at(study) + ")") +
                ", and what one more halving would cost (t = a dx^−k fitted to these runs' wall "
                "times) and remove (from the observed order).";
  return mstch::map{
      {"intro", intro}, {"columns", columns}, {"rows", rows}, {"sentences", sentences}};
}

}  // namespace sphwall::report
