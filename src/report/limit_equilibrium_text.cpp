#include "report/limit_equilibrium_text.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

#include "contract/run_folder.hpp"
#include "report/json_path.hpp"
#include "report/number_cell.hpp"

namespace sphwall::report {

namespace keys = contract::summary;
namespace design = keys::design;
namespace onsets = keys::onsets;

namespace {

std::string number(double v) { return format_significant(v, 3); }
std::string in_g(double over_g) { return number(over_g) + " g"; }
std::string factor_text(double f) { return std::isinf(f) ? "∞ (no thrust)" : number(f); }
std::string kilonewtons(double newtons) { return number(newtons * 1e-3) + " kN/m"; }

// "A", "A and B", "A, B and C".
std::string listed(const std::vector<std::string>& items, const std::string& last = " and ") {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? last : ", ";
    text += items[i];
  }
  return text;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const auto& item : items) {
    if (item.empty()) continue;
    if (!text.empty()) text += separator;
    text += item;
  }
  return text;
}

// The clauses as sentences, each about one thing: capitalised, each ending in a full stop.
std::string sentences(const std::vector<std::string>& clauses) {
  std::vector<std::string> out;
  for (std::string clause : clauses) {
    if (clause.empty()) continue;
    clause[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(clause[0])));
    out.push_back(clause + ".");
  }
  return joined(out, " ");
}

const nlohmann::json* design_of(const nlohmann::json& summary) {
  const nlohmann::json* d = find_path(summary, keys::kDesignChecks);
  return d != nullptr && d->is_object() ? d : nullptr;
}

bool computed(const nlohmann::json& d) {
  return text_at(d, design::kStatus) != design::status::kNotComputed;
}

// "t = 2.46 s", "t = 1 s and 5 s"; empty when the list holds no time.
std::string times_text(const nlohmann::json* times) {
  std::vector<std::string> items;
  if (times != nullptr && times->is_array()) {
    for (const auto& t : *times) {
      if (t.is_number()) items.push_back(number(t.get<double>()) + " s");
    }
  }
  return items.empty() ? std::string() : "t = " + listed(items);
}

struct Onset {
  double time;    // s
  double over_g;  // g at that time, in the scene's 1 g
};

std::optional<Onset> onset_of(const nlohmann::json& summary, const std::string& key) {
  const std::string at = keys::path(keys::kSimulatedOnsets, key);
  const auto time = number_at(summary, keys::path(at, onsets::kTime));
  const auto over_g = number_at(summary, keys::path(at, onsets::kGravityG));
  if (!time || !over_g) return std::nullopt;
  return Onset{*time, *over_g};
}

std::string critical_path(const FailureMode& mode) {
  return keys::path(design::kCriticalGravity, mode.critical_key);
}

std::optional<double> critical_over_g(const nlohmann::json& d, const FailureMode& mode) {
  return number_at(d, keys::path(critical_path(mode), design::kGravityOverG));
}

// "the slope's factor falls to 1 at 2.46 g (t = 2.46 s)", "… has no critical g (note)".
std::string critical_clause(const nlohmann::json& d, const FailureMode& mode) {
  if (const auto g = critical_over_g(d, mode)) {
    const std::string times =
        times_text(find_path(d, keys::path(critical_path(mode), design::critical::kTimes)));
    return fmt::format("{} falls to 1 at {} ({})", mode.factor_name, in_g(*g),
                       times.empty() ? "not reached in the run" : times);
  }
  const std::string note = text_at(d, keys::path(critical_path(mode), design::critical::kNote));
  if (note.empty()) return {};
  return fmt::format("{} has no critical g ({})", mode.factor_name, note);
}

// "the wall slid from 2.76 g (t = 2.76 s; 0.292 × its critical g)", or the mode's none_name.
std::string onset_clause(const nlohmann::json& summary, const nlohmann::json* d,
                         const FailureMode& mode) {
  const auto onset = onset_of(summary, mode.onset_key);
  if (!onset) return mode.none_name;
  const auto critical = d != nullptr ? critical_over_g(*d, mode) : std::nullopt;
  const std::string ratio = critical && *critical > 0.0
                                ? number(onset->over_g / *critical) + " × its critical g"
                                : std::string("no critical g to compare");
  return fmt::format("{} {} (t = {} s; {})", mode.onset_name, in_g(onset->over_g),
                     number(onset->time), ratio);
}

// The check of `mode` at the design g against what the run shows, after `lead` (which says
// that the check passes and how the wall moved); `before` names the wall's own onset.
std::string assumption_text(const nlohmann::json& summary, const nlohmann::json& d,
                            const FailureMode& mode, const std::string& lead,
                            const std::string& before) {
  const std::string g = design_gravity_text(d);
  std::vector<std::string> clauses;
  const auto factor = factor_value(d, mode.factor_key);
  clauses.push_back(fmt::format("{}({}) = {} assumes the soil at rest behind the wall", mode.symbol,
                                g, factor ? factor_text(*factor) : std::string("—")));
  bool shown = false;
  const auto slope = onset_of(summary, onsets::kSlopeFailure);
  const auto wall = onset_of(summary, mode.onset_key);
  if (slope && (!wall || slope->time <= wall->time)) {
    std::string clause =
        fmt::format("the slope failed {}at {} (t = {} s{})", wall ? "first, " : "",
                    in_g(slope->over_g), number(slope->time),
                    wall ? fmt::format(", {} s {}", number(wall->time - slope->time), before) : "");
    if (const auto f = factor_on_curve(d, design::kSlopeFactor, slope->over_g)) {
      clause += fmt::format(", where the checks' curve gives F_slope({}) = {}", in_g(slope->over_g),
                            number(*f));
    }
    clauses.push_back(clause);
    shown = true;
  }
  const auto slope_factor = factor_value(d, design::kSlopeFactor);
  if (slope_factor && *slope_factor < 1.0) {
    clauses.push_back(
        fmt::format("the checks' own F_slope({}) = {} is below 1", g, number(*slope_factor)));
    shown = true;
  }
  const auto horizontal = number_at(d, design::kActiveForceHorizontal);
  const auto final_thrust = number_at(summary, keys::path(keys::kWall, keys::wall::kFinalThrustX));
  std::string thrust_figures;
  if (horizontal && final_thrust) {
    const double simulated = std::abs(*final_thrust);
    if (*horizontal <= 0.0 && simulated > 0.0) {
      clauses.push_back(fmt::format(
          "the checks find no thrust at {} (the soil stands), while the soil's thrust on the "
          "simulated wall ends at {}",
          g, kilonewtons(simulated)));
      shown = true;
    } else if (simulated > *horizontal) {
      clauses.push_back(fmt::format(
          "the soil's thrust on the simulated wall ends at {}, {} × the E_h({}) = {} that {} uses",
          kilonewtons(simulated), number(simulated / *horizontal), g, kilonewtons(*horizontal),
          mode.symbol));
      shown = true;
    } else {
      thrust_figures = fmt::format("the simulated thrust ends at {}, E_h({}) = {}",
                                   kilonewtons(simulated), g, kilonewtons(*horizontal));
    }
  }
  if (!shown) {
    std::vector<std::string> figures;
    if (slope_factor) figures.push_back(fmt::format("F_slope({}) = {}", g, number(*slope_factor)));
    if (!thrust_figures.empty()) figures.push_back(thrust_figures);
    clauses.push_back("no figure of the summary shows which of its assumptions differs" +
                      (figures.empty() ? std::string() : " (" + joined(figures, "; ") + ")"));
  }
  clauses.insert(clauses.begin(), lead);
  return sentences(clauses);
}

std::string millimetres(double metres) { return number(metres * 1e3) + " mm"; }

bool flag(const nlohmann::json& d, const std::string& key) {
  const nlohmann::json* f = find_path(d, key);
  return f != nullptr && f->is_boolean() && f->get<bool>();
}

}  // namespace

const FailureMode& sliding_mode() {
  static const FailureMode mode{
      design::kSlidingFactor,
      design::critical::kSliding,
      onsets::kWallSliding,
      "F_s",
      "the wall's sliding factor",
      "the wall slid from",
      fmt::format("the wall did not move {}", millimetres(contract::kSlidDisplacementM))};
  return mode;
}

const FailureMode& overturning_mode() {
  static const FailureMode mode{
      design::kOverturningFactor,
      design::critical::kOverturning,
      onsets::kWallTilting,
      "F_t",
      "the wall's overturning factor",
      fmt::format("the wall tilted past {}° from", number(contract::kTiltedDeg)),
      fmt::format("the wall did not tilt past {}°", number(contract::kTiltedDeg))};
  return mode;
}

const FailureMode& slope_mode() {
  static const FailureMode mode{
      design::kSlopeFactor, design::critical::kSlope, onsets::kSlopeFailure,   "F_slope",
      "the slope's factor", "the slope failed at",    "the slope did not fail"};
  return mode;
}

std::optional<double> factor_value(const nlohmann::json& design_checks, const std::string& key) {
  const nlohmann::json* f = find_path(design_checks, key);
  if (f == nullptr) return std::nullopt;
  if (f->is_number()) return f->get<double>();
  if (f->is_string() && f->get<std::string>() == "inf") {
    return std::numeric_limits<double>::infinity();
  }
  return std::nullopt;
}

std::optional<double> factor_on_curve(const nlohmann::json& design_checks, const std::string& key,
                                      double gravity_over_g) {
  const nlohmann::json* g =
      find_path(design_checks, keys::path(design::kCurve, design::kGravityOverG));
  const nlohmann::json* f = find_path(design_checks, keys::path(design::kCurve, key));
  if (g == nullptr || f == nullptr || !g->is_array() || !f->is_array()) return std::nullopt;
  const std::size_t n = std::min(g->size(), f->size());
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto& g0 = (*g)[i];
    const auto& g1 = (*g)[i + 1];
    if (!g0.is_number() || !g1.is_number()) continue;
    const double a = g0.get<double>(), b = g1.get<double>();
    if (gravity_over_g < std::min(a, b) || gravity_over_g > std::max(a, b)) continue;
    const auto& f0 = (*f)[i];
    const auto& f1 = (*f)[i + 1];
    if (!f0.is_number() || !f1.is_number()) return std::nullopt;
    const double s = b != a ? (gravity_over_g - a) / (b - a) : 0.0;
    return f0.get<double>() + s * (f1.get<double>() - f0.get<double>());
  }
  return std::nullopt;
}

std::string design_gravity_text(const nlohmann::json& d) {
  const auto design_g = number_at(d, design::kDesignGravity);
  const auto unit = number_at(d, design::kUnitGravity);
  if (design_g && unit && *unit > 0.0) return in_g(*design_g / *unit);
  if (design_g) return number(*design_g) + " m/s²";
  return "the design gravity";
}

std::string design_factors_sentence(const nlohmann::json& summary) {
  const nlohmann::json* d = design_of(summary);
  if (d == nullptr) return {};
  if (!computed(*d)) {
    std::vector<std::string> messages;
    if (const nlohmann::json* m = find_path(*d, design::kMessages); m && m->is_array()) {
      for (const auto& message : *m) {
        if (message.is_string()) messages.push_back(message.get<std::string>());
      }
    }
    return "No limit-equilibrium check could be made for this scene" +
           (messages.empty() ? std::string() : ": " + joined(messages, "; ")) + ".";
  }
  std::vector<std::string> items;
  const auto against = [&](const FailureMode& mode, const std::string& minimum_key) {
    const auto f = factor_value(*d, mode.factor_key);
    if (!f) return;
    const auto minimum = number_at(*d, minimum_key);
    std::string item = mode.symbol + " = " + factor_text(*f);
    if (minimum && std::isfinite(*f)) {
      item += fmt::format(" ({} {})", *f >= *minimum ? "≥" : "<", number(*minimum));
    }
    items.push_back(item);
  };
  against(sliding_mode(), design::kSlidingMinimum);
  against(overturning_mode(), design::kOverturningMinimum);
  if (const auto f = factor_value(*d, design::kSlopeFactor)) {
    items.push_back(fmt::format("F_slope = {} ({} 1)", number(*f), *f >= 1.0 ? "≥" : "<"));
  }
  if (items.empty()) return {};
  return fmt::format("At the design {} the limit-equilibrium checks give {}.",
                     design_gravity_text(*d), listed(items));
}

std::string critical_gravity_sentence(const nlohmann::json& summary) {
  const nlohmann::json* d = design_of(summary);
  if (d == nullptr || !computed(*d) || find_path(*d, design::kCriticalGravity) == nullptr)
    return {};
  std::vector<std::string> clauses;
  for (const FailureMode* mode : {&sliding_mode(), &overturning_mode(), &slope_mode()}) {
    clauses.push_back(critical_clause(*d, *mode));
  }
  if (joined(clauses, "").empty()) return {};
  // "Limit equilibrium: " before the first factor's sentence, one sentence a factor.
  for (auto& clause : clauses) {
    if (clause.empty()) continue;
    clause = "Limit equilibrium: " + clause;
    break;
  }
  return sentences(clauses);
}

std::string onsets_sentence(const nlohmann::json& summary) {
  const nlohmann::json* o = find_path(summary, keys::kSimulatedOnsets);
  if (o == nullptr || !o->is_object()) return {};
  const nlohmann::json* d = design_of(summary);
  std::vector<std::string> clauses;
  for (const FailureMode* mode : {&sliding_mode(), &overturning_mode(), &slope_mode()}) {
    clauses.push_back(onset_clause(summary, d, *mode));
  }
  clauses.front() = "The run: " + clauses.front();
  return sentences(clauses);
}

std::string differing_assumption_sentence(const nlohmann::json& summary) {
  const nlohmann::json* d = design_of(summary);
  if (d == nullptr || !computed(*d)) return {};
  const std::string g = design_gravity_text(*d);
  std::vector<std::string> sentences;
  const auto moved = number_at(summary, keys::path(keys::kWall, keys::wall::kMaxAbsDisplacementX));
  const auto height = number_at(*d, design::kRetainedHeight);
  if (flag(*d, design::kSlidingPass) && moved && height && *height > 0.0 &&
      *moved > 0.01 * *height) {
    const std::string lead = fmt::format(
        "The sliding check passes at the design {}, yet the simulated wall slid {} ({} H, H = {} m "
        "the retained height)",
        g, millimetres(*moved), number(*moved / *height), number(*height));
    sentences.push_back(assumption_text(summary, *d, sliding_mode(), lead, "before the wall slid"));
  }
  const auto overturned = number_at(summary, keys::path(keys::kWall, keys::wall::kOverturnedTime));
  if (flag(*d, design::kOverturningPass) && overturned) {
    const std::string lead = fmt::format(
        "The overturning check passes at the design {}, yet the simulated wall "
        "overturned at t = {} s",
        g, number(*overturned));
    sentences.push_back(
        assumption_text(summary, *d, overturning_mode(), lead, "before the wall tilted"));
  }
  return joined(sentences, " ");
}

std::string limit_equilibrium_comparison(const nlohmann::json& summary) {
  return joined({design_factors_sentence(summary), critical_gravity_sentence(summary),
                 onsets_sentence(summary), differing_assumption_sentence(summary)},
                " ");
}

}  // namespace sphwall::report
