#include "report/limit_equilibrium_section.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <tuple>

#include "contract/run_folder.hpp"
#include "report/json_path.hpp"
#include "report/limit_equilibrium_text.hpp"
#include "report/number_cell.hpp"
#include "report/soil_strength_text.hpp"
#include "report/summary_rows.hpp"
#include "report/thrust_along_run_section.hpp"
#include "report/value_cells.hpp"

namespace sphwall::report {

namespace fs = std::filesystem;
namespace keys = contract::summary;
namespace design = keys::design;

namespace {

const std::string kDesign = keys::kDesignChecks;
std::string at(const std::string& key) { return keys::path(kDesign, key); }

std::string yes_no(const nlohmann::json& summary, const std::string& key) {
  const nlohmann::json* f = find_path(summary, key);
  if (f == nullptr || !f->is_boolean()) return "—";
  return f->get<bool>() ? "yes" : "no";
}

// A row of a factor against its minimum, marked by the summary's pass flag.
mstch::map check_row(const nlohmann::json& summary, const std::string& label,
                     const std::string& factor_key, const std::string& minimum_key,
                     const std::string& pass_key) {
  const nlohmann::json* pass = find_path(summary, at(pass_key));
  const bool passes = pass != nullptr && pass->is_boolean() && pass->get<bool>();
  return mstch::map{{"label", label},
                    {"cells", mstch::array{value_entry(summary, at(factor_key), "value"),
                                           value_entry(summary, at(minimum_key), "limit")}},
                    {"verdict", std::string(passes ? "pass" : "fail")},
                    {"verdict_class", std::string(passes ? "pass" : "fail")}};
}

// Bearing resistance R/V of the foundation soil (EN 1997-1 Annex D, docs/method.md §22c) under
// the active and the at-rest thrust, or why there is none (a wall on a fixed boundary).
mstch::array bearing_check_rows(const nlohmann::json& summary) {
  namespace bk = design::bearing;
  const std::string bearing = at(design::kBearing);
  mstch::array rows;
  const nlohmann::json* applies = find_path(summary, keys::path(bearing, bk::kApplies));
  if (applies == nullptr || !applies->is_boolean()) return rows;
  if (!applies->get<bool>()) {
    rows.push_back(mstch::map{
        {"label", std::string("Bearing resistance R/V")},
        {"cells", mstch::array{text_entry("—", "value"),
                               text_entry(text_at(summary, keys::path(bearing, bk::kNote)),
                                          "limit")}},
        {"verdict", std::string("not checked")},
        {"verdict_class", std::string("")}});
    return rows;
  }
  for (const auto& [key, label, carries, yields] :
       {std::tuple{bk::kFactor, "Bearing resistance R/V (EN 1997-1 Annex D)", "pass", "fail"},
        std::tuple{bk::kAtRestFactor, "Bearing R/V at rest (K0)", "carries at rest",
                   "yields at rest"}}) {
    const auto f = number_at(summary, keys::path(bearing, key));
    if (!f) continue;
    const bool holds = *f >= 1.0;
    rows.push_back(mstch::map{
        {"label", std::string(label)},
        {"cells", mstch::array{value_entry(summary, keys::path(bearing, key), "value"),
                               text_entry("1: below it the ground under the base yields", "limit")}},
        {"verdict", std::string(holds ? carries : yields)},
        {"verdict_class", std::string(holds ? "pass" : "fail")}});
  }
  return rows;
}

mstch::array design_checks_rows(const nlohmann::json& summary) {
  mstch::array rows;
  if (find_path(summary, at(design::kSlidingFactor)) != nullptr) {
    rows.push_back(check_row(summary, "Sliding F_s", design::kSlidingFactor,
                             design::kSlidingMinimum, design::kSlidingPass));
  }
  if (find_path(summary, at(design::kOverturningFactor)) != nullptr) {
    rows.push_back(check_row(summary, "Overturning F_t", design::kOverturningFactor,
                             design::kOverturningMinimum, design::kOverturningPass));
  }
  // Under the at-rest thrust (docs/method.md §22a): below 1 the wall must move, towards the
  // active state, before it can stand; not a design criterion, so the limit is 1.
  for (const auto& [key, label] :
       {std::pair{design::kAtRestSlidingFactor, "Sliding F_s at rest (K0)"},
        std::pair{design::kAtRestOverturningFactor, "Overturning F_t at rest (K0)"}}) {
    const auto f = factor_value(*find_path(summary, kDesign), key);
    if (!f) continue;
    const bool stands = *f >= 1.0;
    rows.push_back(mstch::map{
        {"label", std::string(label)},
        {"cells", mstch::array{value_entry(summary, at(key), "value"),
                               text_entry("1: below it the wall moves towards the active state",
                                          "limit")}},
        {"verdict", std::string(stands ? "stands at rest" : "moves")},
        {"verdict_class", std::string(stands ? "pass" : "fail")}});
  }
  if (find_path(summary, at(design::kBaseEccentricity)) != nullptr) {
    rows.push_back(check_row(summary, "Bearing: eccentricity e within ±b/6",
                             design::kBaseEccentricity, design::kMiddleThirdLimit,
                             design::kMiddleThirdPass));
  }
  for (auto& row : bearing_check_rows(summary)) rows.push_back(std::move(row));
  if (const auto f = factor_value(*find_path(summary, kDesign), design::kSlopeFactor)) {
    const bool stands = *f >= 1.0;
    rows.push_back(
        mstch::map{{"label", std::string("Slope F_slope")},
                   {"cells", mstch::array{value_entry(summary, at(design::kSlopeFactor), "value"),
                                          text_entry("none set: fails below 1", "limit")}},
                   {"verdict", std::string(stands ? "stands" : "fails")},
                   {"verdict_class", std::string(stands ? "pass" : "fail")}});
  }
  return rows;
}

mstch::map wedge_rows(const nlohmann::json& summary) {
  mstch::array rows;
  const nlohmann::json* strength = find_path(summary, at(design::kSoilStrength));
  rows.push_back(text_row("soil strength used (the run's soil)", "",
                          strength ? soil_strength_sentence(*strength) : "—"));
  add_row(rows, summary, at(design::kRetainedHeight), "retained height H", "m");
  add_row(rows, summary, at(design::kWallFrictionAngle), "wall friction angle δ", "°");
  add_row(rows, summary, at(design::kWallAdhesion), "wall adhesion c_w", "kPa", 1e-3);
  add_row(rows, summary, at(design::kKaTrialWedge), "K_a of the trial wedge, 2E_a/(γH²)", "-");
  if (find_path(summary, at(design::kKaCoulomb)) != nullptr) {
    add_row(rows, summary, at(design::kKaCoulomb), "K_a, Coulomb's closed form", "-");
  } else {
    rows.push_back(text_row("K_a, Coulomb's closed form", "-",
                            "none: only for a planar backfill without cohesion, β ≤ φ"));
  }
  add_row(rows, summary, at(design::kTensionCrackDepth), "tension-crack depth z_c = 2c/(γ√K_a)",
          "m");
  add_row(rows, summary, at(design::kSlipAngle), "critical slip angle ρ", "°");
  add_row(rows, summary, at(design::kWedgeWeight), "wedge weight W", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kActiveForce), "active force E_a", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kAdhesionForce), "adhesion on the back C_w", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kActiveForceHorizontal), "E_h, towards the toe", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kActiveForceVertical), "E_v, downward", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kActiveForceHeight), "height of the thrust above the heel",
          "m");
  add_row(rows, summary, at(design::kAtRestCoefficient), "K0 of the run's initial stress", "-");
  add_row(rows, summary, at(design::kAtRestForceHorizontal),
          "E_h at rest, ∫K0 σ_v dy (no crack, no cohesion)", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kAtRestForceVertical), "E_v at rest, downward", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kAtRestForceHeight), "height of the at-rest thrust", "m");
  rows.push_back(text_row("the soil stands by itself (no thrust)", "",
                          yes_no(summary, at(design::kSoilStands))));
  rows.push_back(text_row(
      "critical plane bounded by the soil's end", "",
      yes_no(summary, keys::path(at(design::kCriticalWedge), design::wedge::kAtBackLimit))));
  return rows_table(rows);
}

mstch::map wall_rows(const nlohmann::json& summary) {
  mstch::array rows;
  add_row(rows, summary, at(design::kWallWeight), "wall weight G", "kN/m", 1e-3);
  add_row(rows, summary, at(design::kCentroidToToe), "its centroid to the toe x_0", "m");
  add_row(rows, summary, at(design::kBaseResultantFromToe), "base resultant from the toe x_R", "m");
  add_row(rows, summary, at(design::kBaseEccentricity), "eccentricity e (+ towards the toe)", "m");
  add_row(rows, summary, at(design::kMiddleThirdLimit), "middle-third limit b/6", "m");
  rows.push_back(
      text_row("resultant in the middle third", "", yes_no(summary, at(design::kMiddleThirdPass))));
  for (const auto& [key, label] : {std::pair{design::kToePressure, "toe pressure"},
                                   std::pair{design::kHeelPressure, "heel pressure"}}) {
    if (number_at(summary, at(key))) {
      add_row(rows, summary, at(key), label, "kPa", 1e-3);
    } else if (text_at(summary, at(key)) == "inf") {
      rows.push_back(text_row(label, "kPa", "∞"));
    }
  }
  namespace bk = design::bearing;
  const auto b = [](const char* key) { return keys::path(at(design::kBearing), key); };
  if (number_at(summary, b(bk::kFactor))) {
    rows.push_back(text_row("bearing resistance by", "", text_at(summary, b(bk::kMethod))));
    rows.push_back(text_row("foundation soil", "", text_at(summary, b(bk::kMaterial))));
    add_row(rows, summary, b(bk::kFrictionAngle), "its friction angle φ", "°");
    add_row(rows, summary, b(bk::kCohesion), "its cohesion c", "kPa", 1e-3);
    add_row(rows, summary, b(bk::kOverburdenDepth), "overburden depth at the toe", "m");
    add_row(rows, summary, b(bk::kEffectiveWidth), "effective width B′ = B − 2e", "m");
    add_row(rows, summary, b(bk::kNq), "N_q", "-");
    add_row(rows, summary, b(bk::kNc), "N_c", "-");
    add_row(rows, summary, b(bk::kNgamma), "N_γ", "-");
    add_row(rows, summary, b(bk::kIq), "i_q (inclination)", "-");
    add_row(rows, summary, b(bk::kIc), "i_c", "-");
    add_row(rows, summary, b(bk::kIgamma), "i_γ", "-");
    add_row(rows, summary, b(bk::kBaseNormal), "base normal force V", "kN/m", 1e-3);
    add_row(rows, summary, b(bk::kResistance), "bearing resistance R", "kN/m", 1e-3);
    add_row(rows, summary, b(bk::kAtRestResistance), "R under the at-rest thrust", "kN/m", 1e-3);
  }
  return rows_table(rows);
}

// The earth-pressure case: the trial wedge's K_a and E_a beside the simulated active thrust.
mstch::node thrust_against_simulation(const nlohmann::json& summary) {
  namespace v = keys::validation;
  const std::string ratio = keys::path(keys::kValidation, v::kActiveRatio);
  if (!number_at(summary, ratio)) return false;
  mstch::array rows;
  const auto validation = [](const char* key) { return keys::path(keys::kValidation, key); };
  add_row(rows, summary, at(design::kKaTrialWedge), "K_a of the trial wedge", "-");
  add_row(rows, summary, validation(v::kKaRankine), "K_a of Rankine, tan²(45° − φ/2)", "-");
  add_row(rows, summary, at(design::kActiveForce), "E_a of the trial wedge", "kN/m", 1e-3);
  add_row(rows, summary, validation(v::kActiveReference), "½ K_a γ H² (Rankine)", "kN/m", 1e-3);
  add_row(rows, summary, validation(v::kActiveThrust),
          "simulated active thrust (wall moved 0.001 H to 0.01 H)", "kN/m", 1e-3);
  add_row(rows, summary, ratio, "simulated thrust / ½ K_a γ H²", "-");
  const std::string simulated = validation(v::kActiveThrust);
  const auto thrust = number_at(summary, simulated);
  const auto wedge = number_at(summary, at(design::kActiveForce));
  if (thrust && wedge && *wedge > 0.0) {
    rows.push_back(number_row("simulated thrust / E_a of the trial wedge", "-", *thrust,
                              summary_key(simulated), 1.0 / *wedge));
  }
  return rows_table(rows);
}

// One row per gravity of the schedule (design_checks.levels).
mstch::array level_rows(const nlohmann::json& summary) {
  mstch::array rows;
  const nlohmann::json* levels = find_path(summary, at(design::kLevels));
  if (levels == nullptr || !levels->is_array()) return rows;
  for (std::size_t i = 0; i < levels->size(); ++i) {
    const std::string level = fmt::format("{}.{}.", at(design::kLevels), i);
    mstch::array cells{
        value_entry(summary, level + design::kGravityOverG, "g"),
        value_entry(summary, level + design::kGravity, "gravity"),
        value_entry(summary, level + design::kActiveForce, "active_force", 1e-3),
        value_entry(summary, level + design::kTensionCrackDepth, "crack"),
        value_entry(summary, level + design::kSlipAngle, "slip_angle"),
        value_entry(summary, level + design::kSlidingFactor, "sliding"),
        value_entry(summary, level + design::kOverturningFactor, "overturning"),
        value_entry(summary, level + design::kAtRestForceHorizontal, "at_rest_force", 1e-3),
        value_entry(summary, level + design::kAtRestSlidingFactor, "at_rest_sliding"),
        value_entry(summary, level + design::kAtRestOverturningFactor, "at_rest_overturning"),
        value_entry(summary, level + design::kSlopeFactor, "slope"),
        text_entry(yes_no(summary, level + design::kMiddleThirdPass), "middle_third"),
        value_entry(summary, level + design::kToePressure, "toe_pressure", 1e-3),
        value_entry(summary, level + design::kBearingFactor, "bearing"),
        value_entry(summary, level + design::kAtRestBearingFactor, "at_rest_bearing")};
    rows.push_back(mstch::map{{"cells", cells}});
  }
  return rows;
}

// The critical g of each factor, when the schedule reaches it, and the simulated onset of its
// failure with the ratio of the two g (a derived cell: the onset's g over the critical g).
mstch::array critical_rows(const nlohmann::json& summary) {
  mstch::array rows;
  namespace on = keys::onsets;
  const std::vector<std::pair<const FailureMode*, std::string>> modes{
      {&sliding_mode(), "sliding F_s ↔ wall sliding"},
      {&overturning_mode(), "overturning F_t ↔ wall tilting"},
      {&slope_mode(), "slope F_slope ↔ slope failure"}};
  for (const auto& [mode, label] : modes) {
    const std::string critical = keys::path(at(design::kCriticalGravity), mode->critical_key);
    if (find_path(summary, critical) == nullptr) continue;
    mstch::array cells;
    const auto over_g = number_at(summary, keys::path(critical, design::kGravityOverG));
    const std::string times_key = keys::path(critical, design::critical::kTimes);
    const nlohmann::json* times = find_path(summary, times_key);
    const bool reached = times != nullptr && times->is_array() && !times->empty();
    if (over_g) {
      cells.push_back(
          number_entry(*over_g, keys::path(critical, design::kGravityOverG), "critical_g"));
      cells.push_back(
          value_entry(summary, keys::path(critical, design::kGravity), "critical_gravity"));
      cells.push_back(reached ? value_entry(summary, times_key + ".0", "critical_time")
                              : text_entry("not reached in the run", "critical_time"));
    } else {
      cells.push_back(
          text_entry("none: " + text_at(summary, keys::path(critical, design::critical::kNote)),
                     "critical_g"));
      cells.push_back(text_entry("—", "critical_gravity"));
      cells.push_back(text_entry("—", "critical_time"));
    }
    const std::string onset = keys::path(keys::kSimulatedOnsets, mode->onset_key);
    const auto onset_g = number_at(summary, keys::path(onset, on::kGravityG));
    if (onset_g) {
      cells.push_back(number_entry(*onset_g, keys::path(onset, on::kGravityG), "onset_g"));
      cells.push_back(value_entry(summary, keys::path(onset, on::kTime), "onset_time"));
      cells.push_back(
          over_g && *over_g > 0.0
              ? number_entry(*onset_g, keys::path(onset, on::kGravityG), "ratio", 1.0 / *over_g)
              : text_entry("—", "ratio"));
    } else {
      const bool in_summary = find_path(summary, keys::kSimulatedOnsets) != nullptr;
      cells.push_back(text_entry(in_summary ? "not in the run" : "—", "onset_g"));
      cells.push_back(text_entry("—", "onset_time"));
      cells.push_back(text_entry("—", "ratio"));
    }
    rows.push_back(mstch::map{{"label", label}, {"cells", cells}});
    // Every further time the schedule rises to the critical g, one row each.
    for (std::size_t k = 1; reached && k < times->size(); ++k) {
      rows.push_back(mstch::map{
          {"label", std::string("(reached again)")},
          {"cells",
           mstch::array{text_entry("", "critical_g"), text_entry("", "critical_gravity"),
                        value_entry(summary, fmt::format("{}.{}", times_key, k), "critical_time"),
                        text_entry("", "onset_g"), text_entry("", "onset_time"),
                        text_entry("", "ratio")}}});
    }
  }
  return rows;
}

// {items: [{name, text}]} of simulated_onsets.criteria; false without them.
mstch::node onset_criteria(const nlohmann::json& summary) {
  mstch::array items;
  namespace on = keys::onsets;
  const nlohmann::json* criteria =
      find_path(summary, keys::path(keys::kSimulatedOnsets, on::kCriteria));
  if (criteria == nullptr || !criteria->is_object()) return false;
  for (const auto& [name, text] : criteria->items()) {
    if (!text.is_string()) continue;
    std::string label = name;
    for (char& c : label) c = c == '_' ? ' ' : c;
    items.push_back(mstch::map{{"name", label}, {"text", text.get<std::string>()}});
  }
  return items.empty() ? mstch::node(false) : mstch::node(mstch::map{{"items", items}});
}

// The slope's critical circle and plane side by side, then where the least one ends.
mstch::node slope_tables(const nlohmann::json& summary) {
  namespace sk = design::slope;
  const std::string slope = at(design::kSlope);
  if (find_path(summary, slope) == nullptr) return false;
  const std::string circle = keys::path(slope, sk::kCircle);
  const std::string plane = keys::path(slope, sk::kPlane);
  const auto entry = [&](const std::string& surface, const std::string& key,
                         const std::string& column) {
    return find_path(summary, surface) != nullptr
               ? value_entry(summary, keys::path(surface, key), column)
               : text_entry("—", column);
  };
  const auto circle_entry = [&](const std::string& key) { return entry(circle, key, "circle"); };
  const auto plane_entry = [&](const std::string& key) { return entry(plane, key, "plane"); };
  mstch::array rows;
  const auto row = [&](const std::string& label, const std::string& unit, mstch::map circle_cell,
                       mstch::map plane_cell) {
    rows.push_back(
        mstch::map{{"label", label},
                   {"unit", unit},
                   {"cells", mstch::array{std::move(circle_cell), std::move(plane_cell)}}});
  };
  row("factor of safety", "-", circle_entry(sk::kFactor), plane_entry(sk::kFactor));
  row("entry x", "m", circle_entry(keys::path(sk::kEntry, "0")),
      plane_entry(keys::path(sk::kEntry, "0")));
  row("entry y", "m", circle_entry(keys::path(sk::kEntry, "1")),
      plane_entry(keys::path(sk::kEntry, "1")));
  row("exit x", "m", circle_entry(keys::path(sk::kExit, "0")),
      plane_entry(keys::path(sk::kExit, "0")));
  row("exit y", "m", circle_entry(keys::path(sk::kExit, "1")),
      plane_entry(keys::path(sk::kExit, "1")));
  row("centre x", "m", circle_entry(keys::path(sk::kCentre, "0")), text_entry("—", "plane"));
  row("centre y", "m", circle_entry(keys::path(sk::kCentre, "1")), text_entry("—", "plane"));
  row("radius", "m", circle_entry(sk::kRadius), text_entry("—", "plane"));
  row("inclination", "°", text_entry("—", "circle"), plane_entry(sk::kAngle));

  mstch::array least;
  add_row(least, summary, keys::path(slope, sk::kFactor), "least factor of safety", "-");
  least.push_back(text_row("by", "", text_at(summary, keys::path(slope, sk::kMethod), "—")));
  least.push_back(
      text_row("its exit lies", "", text_at(summary, keys::path(slope, sk::kPosition), "—")));
  add_row(least, summary, keys::path(slope, sk::kExitDistanceToWall),
          "exit's distance from the wall's back", "m");
  return mstch::map{{"surfaces", rows}, {"least", rows_table(least)}};
}

mstch::map simulated_rows(const nlohmann::json& summary) {
  mstch::array rows;
  const std::string sim = at(design::kSimulated);
  add_row(rows, summary, keys::path(sim, design::simulated::kMaxAbsDisplacementX),
          "largest horizontal displacement", "mm", 1e3);
  add_row(rows, summary, keys::path(sim, design::simulated::kMaxAbsTilt), "largest tilt", "°");
  return rows_table(rows);
}

// An image of the run folder, when it is there: {src}.
mstch::node figure(const fs::path& folder, const fs::path& file) {
  if (!fs::exists(folder / file)) return false;
  return mstch::map{{"src", file.generic_string()}};
}

mstch::node messages_list(const nlohmann::json& d) {
  mstch::array items;
  if (const nlohmann::json* m = find_path(d, design::kMessages); m && m->is_array()) {
    for (const auto& message : *m) {
      if (message.is_string()) items.push_back(mstch::map{{"text", message.get<std::string>()}});
    }
  }
  return items.empty() ? mstch::node(false) : mstch::node(mstch::map{{"items", items}});
}

}  // namespace

mstch::node limit_equilibrium_section(const nlohmann::json& summary, const fs::path& run_folder) {
  const nlohmann::json* d = find_path(summary, kDesign);
  if (d == nullptr || !d->is_object()) return false;
  const bool computed = text_at(*d, design::kStatus) != design::status::kNotComputed;
  mstch::map section{{"method", text_at(*d, design::kMethod)},
                     {"soil", text_at(*d, design::kSoilMaterial)},
                     {"messages", messages_list(*d)},
                     {"not_computed", !computed}};
  if (!computed) {
    section["verdict"] = design_factors_sentence(summary);
    section["computed"] = false;
    return section;
  }
  std::string verdict = design_factors_sentence(summary);
  const auto moved =
      number_at(*d, keys::path(design::kSimulated, design::simulated::kMaxAbsDisplacementX));
  const auto tilt = number_at(*d, keys::path(design::kSimulated, design::simulated::kMaxAbsTilt));
  const auto height = number_at(*d, design::kRetainedHeight);
  if (moved && tilt) {
    verdict += fmt::format(" The simulated wall moved at most {} mm{} and tilted at most {}°.",
                           format_significant(*moved * 1e3, 3),
                           height && *height > 0.0
                               ? fmt::format(" ({} H)", format_significant(*moved / *height, 3))
                               : std::string(),
                           format_significant(*tilt, 3));
  }
  if (const std::string differs = differing_assumption_sentence(summary); !differs.empty()) {
    verdict += " " + differs;
  }
  // A schedule that holds g has one point on the curve: nothing to plot against g.
  const nlohmann::json* curve_g = find_path(*d, keys::path(design::kCurve, design::kGravityOverG));
  const bool g_varies = curve_g != nullptr && curve_g->is_array() && curve_g->size() >= 2;
  mstch::map computed_part{
      {"checks", design_checks_rows(summary)},
      {"verdict", verdict},
      {"critical_sentence", critical_gravity_sentence(summary)},
      {"onsets_sentence", onsets_sentence(summary)},
      {"wedge", wedge_rows(summary)},
      {"wall", wall_rows(summary)},
      {"simulated", simulated_rows(summary)},
      {"against_simulation", thrust_against_simulation(summary)},
      {"levels", level_rows(summary)},
      {"thrust_along_run", thrust_along_run_section(summary)},
      {"critical", critical_rows(summary)},
      {"criteria", onset_criteria(summary)},
      {"slope", slope_tables(summary)},
      {"plot",
       figure(run_folder, fs::path(contract::kPlotsFolder) / contract::kLimitEquilibriumPlot)},
      {"plot_note", g_varies ? mstch::node(false)
                             : mstch::node(std::string("The schedule holds g: no plot of the "
                                                       "factors against g (they are in the "
                                                       "table above)."))},
      {"surfaces_image",
       figure(run_folder, fs::path(contract::kFramesFolder) / contract::kCriticalSurfacesImage)}};
  section["computed"] = computed_part;
  return section;
}

}  // namespace sphwall::report
