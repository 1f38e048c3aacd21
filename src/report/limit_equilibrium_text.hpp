// The limit-equilibrium checks beside the simulated onsets, in sentences built from the numbers
// of summary.json alone (design_checks, simulated_onsets, wall): what each check gives at the
// design g, the g at which each factor falls to 1, the g and time at which the run showed each
// failure and the ratio of the two, and, where a check passes at the design g while the
// simulated wall slid more than 0.01 H (or overturned), which of the check's assumptions the
// run's figures show to differ. No sentence claims what no number of the summary shows.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace sphwall::report {

// One failure the checks predict and the run can show: the factor's key in design_checks (and
// in its levels and curve), its key in critical_gravity, the onset's key in simulated_onsets,
// and their names in the sentences.
struct FailureMode {
  std::string factor_key;    // design::kSlidingFactor
  std::string critical_key;  // design::critical::kSliding
  std::string onset_key;     // onsets::kWallSliding
  std::string symbol;        // "F_s"
  std::string factor_name;   // "the wall's sliding factor"
  std::string onset_name;    // "the wall slid" (+ " from 2.76 g")
  std::string none_name;     // "the wall did not slide 1 mm", when the run shows no onset
};

// Sliding ↔ wall sliding, overturning ↔ wall tilting, slope ↔ slope failure, in this order.
const FailureMode& sliding_mode();
const FailureMode& overturning_mode();
const FailureMode& slope_mode();

// A factor of design_checks (a number, or +∞ for the summary's "inf"); none when absent.
std::optional<double> factor_value(const nlohmann::json& design, const std::string& key);

// The factor `key` at `gravity_over_g` on design_checks.curve, linear between its two
// neighbouring points; none outside the curve or next to a point without a finite factor.
std::optional<double> factor_on_curve(const nlohmann::json& design, const std::string& key,
                                      double gravity_over_g);

// "3 g": design_checks' design gravity in the schedule's 1 g, or in m/s² when it has no 1 g.
std::string design_gravity_text(const nlohmann::json& design_checks);

// "At the design 3 g the limit-equilibrium checks give F_s = 1.99 (≥ 1.3), F_t = 16.4 (≥ 1.5)
// and F_slope = 0.913 (< 1)." Without a check, why none could be made. Empty without
// design_checks.
std::string design_factors_sentence(const nlohmann::json& summary);

// "Limit equilibrium: the wall's sliding factor falls to 1 at 9.45 g (not reached in the
// run). ... The slope's factor falls to 1 at 2.46 g (t = 2.46 s)." A sentence a factor; empty
// without design_checks.critical_gravity.
std::string critical_gravity_sentence(const nlohmann::json& summary);

// "The run: the wall slid from 2.76 g (t = 2.76 s; 0.292 × its critical g). The wall did not
// tilt past 0.1°. The slope failed at 2.16 g (t = 2.16 s; 0.878 × its critical g)." A sentence
// an onset; empty without simulated_onsets.
std::string onsets_sentence(const nlohmann::json& summary);

// Where the sliding check passes at the design g but the simulated wall slid more than 0.01 H
// (H the retained height), or the overturning check passes but the wall overturned: the
// check's assumption of soil at rest behind the wall against what the run's figures show (the
// slope failing first, the checks' own slope factor, the simulated thrust against the E_h the
// factor uses), each in numbers. Empty otherwise.
std::string differing_assumption_sentence(const nlohmann::json& summary);

// The four above, joined by spaces (those that are not empty).
std::string limit_equilibrium_comparison(const nlohmann::json& summary);

}  // namespace sphwall::report
