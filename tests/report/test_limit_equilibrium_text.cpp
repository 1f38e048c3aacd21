// The limit-equilibrium checks beside the simulated onsets, as the report writes them
// (report/limit_equilibrium_text), from summaries made up here: both sides in numbers with
// their ratio, the differing assumption named in numbers where the sliding check passes but
// the wall slid more than 0.01 H, no such sentence otherwise, and no fixed explanation in any.
// Every expected number is worked out by hand beside it from the made-up values.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "contract/run_folder.hpp"
#include "limit_equilibrium_summaries.hpp"
#include "report/case_sections.hpp"
#include "report/limit_equilibrium_text.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace d = keys::design;
namespace o = keys::onsets;
namespace w = keys::wall;

using testing::wall_behind_failing_slope;

TEST(LimitEquilibriumText, StatesTheChecksAtTheDesignGravity) {
  EXPECT_EQ(report::design_factors_sentence(wall_behind_failing_slope()),
            "At the design 3 g the limit-equilibrium checks give F_s = 1.8 (≥ 1.3), F_t = 16 "
            "(≥ 1.5) and F_slope = 0.9 (< 1).");
}

// Critical g from the checks with the times the schedule reaches them; the onsets with their
// g, times and ratios: 2.76 / 3.4 = 0.8118, 2.16 / 2.05 = 1.0537.
TEST(LimitEquilibriumText, StatesBothSidesAndTheirRatio) {
  const nlohmann::json s = wall_behind_failing_slope();
  EXPECT_EQ(report::critical_gravity_sentence(s),
            "Limit equilibrium: the wall's sliding factor falls to 1 at 3.4 g (not reached in the "
            "run). The wall's overturning factor has no critical g (at least 1 up to 200 m/s²). "
            "The slope's factor falls to 1 at 2.05 g (t = 2.05 s).");
  EXPECT_EQ(report::onsets_sentence(s),
            "The run: the wall slid from 2.76 g (t = 2.76 s; 0.812 × its critical g). The wall did "
            "not tilt past 0.1°. The slope failed at 2.16 g (t = 2.16 s; 1.05 × its critical g).");
}

// F_slope(2.16 g) on the curve: 1.1 + (2.16 − 2)/(2.5 − 2) × (0.95 − 1.1) = 1.052; the wall
// slid 0.8 m = 0.2 × 4 m; the slope failed 2.76 − 2.16 = 0.6 s before the wall slid; the
// simulated thrust is 300 / 150 = 2 × E_h.
TEST(LimitEquilibriumText, PassingCheckWithTheWallSlidPastOnePercentNamesTheAssumption) {
  EXPECT_EQ(report::differing_assumption_sentence(wall_behind_failing_slope()),
            "The sliding check passes at the design 3 g, yet the simulated wall slid 800 mm "
            "(0.2 H, H = 4 m the retained height). F_s(3 g) = 1.8 assumes the soil at rest behind "
            "the wall. The slope failed first, at 2.16 g (t = 2.16 s, 0.6 s before the wall "
            "slid), where the checks' curve gives F_slope(2.16 g) = 1.05. The checks' own "
            "F_slope(3 g) = 0.9 is below 1. The soil's thrust on the simulated wall ends at "
            "300 kN/m, 2 × the E_h(3 g) = 150 kN/m that F_s uses.");
}

TEST(LimitEquilibriumText, NoDifferingAssumptionWithinOnePercentOfTheRetainedHeight) {
  nlohmann::json s = wall_behind_failing_slope();
  s[keys::kWall][w::kMaxAbsDisplacementX] = 0.039;  // below 0.01 × 4 m
  EXPECT_EQ(report::differing_assumption_sentence(s), "");
  s[keys::kWall][w::kMaxAbsDisplacementX] = 0.041;
  EXPECT_NE(report::differing_assumption_sentence(s), "");
}

TEST(LimitEquilibriumText, NoDifferingAssumptionWhenTheCheckFails) {
  nlohmann::json s = wall_behind_failing_slope();
  s[keys::kDesignChecks][d::kSlidingFactor] = 1.1;
  s[keys::kDesignChecks][d::kSlidingPass] = false;
  EXPECT_EQ(report::differing_assumption_sentence(s), "");
  EXPECT_NE(report::design_factors_sentence(s).find("F_s = 1.1 (< 1.3)"), std::string::npos);
}

// The slope stood (no onset, F_slope(3 g) = 1.5) and the thrust stayed below E_h: the sentence
// says that no figure shows which assumption differs, and gives the figures it compared.
TEST(LimitEquilibriumText, SaysSoWhenNoFigureShowsWhichAssumptionDiffers) {
  nlohmann::json s = wall_behind_failing_slope();
  s[keys::kSimulatedOnsets][o::kSlopeFailure] = nullptr;
  s[keys::kDesignChecks][d::kSlopeFactor] = 1.5;
  s[keys::kWall][w::kFinalThrustX] = -100e3;  // the sign says which way: the size is compared
  EXPECT_EQ(report::differing_assumption_sentence(s),
            "The sliding check passes at the design 3 g, yet the simulated wall slid 800 mm "
            "(0.2 H, H = 4 m the retained height). F_s(3 g) = 1.8 assumes the soil at rest behind "
            "the wall. No figure of the summary shows which of its assumptions differs "
            "(F_slope(3 g) = 1.5; the simulated thrust ends at 100 kN/m, E_h(3 g) = 150 kN/m).");
}

TEST(LimitEquilibriumText, NoThrustInTheChecksAgainstTheSimulatedThrust) {
  nlohmann::json s = wall_behind_failing_slope();
  s[keys::kDesignChecks][d::kSlidingFactor] = "inf";
  s[keys::kDesignChecks][d::kActiveForceHorizontal] = 0.0;
  const std::string text = report::differing_assumption_sentence(s);
  EXPECT_NE(text.find("F_s(3 g) = ∞ (no thrust) assumes the soil at rest behind the wall"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("The checks find no thrust at 3 g (the soil stands), while the soil's "
                      "thrust on the simulated wall ends at 300 kN/m"),
            std::string::npos)
      << text;
}

TEST(LimitEquilibriumText, OverturnedWallWithAPassingOverturningCheckNamesTheAssumption) {
  nlohmann::json s = wall_behind_failing_slope();
  s[keys::kWall][w::kMaxAbsDisplacementX] = 0.01;  // no sliding sentence
  s[keys::kWall][w::kOverturnedTime] = 2.9;
  s[keys::kSimulatedOnsets][o::kWallTilting] = {
      {o::kTime, 2.5}, {o::kGravity, 25.0}, {o::kGravityG, 2.5}};
  const std::string text = report::differing_assumption_sentence(s);
  EXPECT_EQ(text.rfind("The overturning check passes at the design 3 g, yet the simulated wall "
                       "overturned at t = 2.9 s. F_t(3 g) = 16 assumes the soil at rest behind "
                       "the wall. The slope failed first, at 2.16 g (t = 2.16 s, 0.34 s before "
                       "the wall tilted)",
                       0),
            0u)
      << text;
}

TEST(LimitEquilibriumText, NotComputedSaysWhyFromTheMessages) {
  const nlohmann::json s = {{keys::kDesignChecks,
                             {{d::kStatus, d::status::kNotComputed},
                              {d::kMessages, {"the wall has no soil behind it"}}}}};
  EXPECT_EQ(report::limit_equilibrium_comparison(s),
            "No limit-equilibrium check could be made for this scene: the wall has no soil "
            "behind it.");
}

TEST(LimitEquilibriumText, FactorOnTheCurveIsLinearBetweenItsPoints) {
  const nlohmann::json design = wall_behind_failing_slope()[keys::kDesignChecks];
  EXPECT_DOUBLE_EQ(*report::factor_on_curve(design, d::kSlopeFactor, 2.0), 1.1);
  EXPECT_DOUBLE_EQ(*report::factor_on_curve(design, d::kSlopeFactor, 2.75), 0.925);
  EXPECT_FALSE(report::factor_on_curve(design, d::kSlopeFactor, 3.5));        // beyond the curve
  EXPECT_FALSE(report::factor_on_curve(design, d::kSlidingFactor, 1.5));      // next to "inf"
  EXPECT_FALSE(report::factor_on_curve(design, d::kOverturningFactor, 2.0));  // not on it
}

// The outcome paragraph holds the comparison and none of the fixed explanations the report
// used to give.
TEST(LimitEquilibriumText, OutcomeHoldsTheNumbersAndNoFixedExplanation) {
  for (const double moved : {0.0005, 0.02, 0.8}) {
    for (const bool passes : {true, false}) {
      nlohmann::json s = wall_behind_failing_slope();
      s[keys::kWall][w::kMaxAbsDisplacementX] = moved;
      s[keys::kDesignChecks][d::kSlidingPass] = passes;
      const std::string text = report::outcome_sentence(s, "gravity ramped from 1 g to 3 g");
      EXPECT_NE(text.find("Limit equilibrium: the wall's sliding factor falls to 1 at 3.4 g"),
                std::string::npos)
          << text;
      EXPECT_NE(text.find("The run: the wall slid from 2.76 g"), std::string::npos) << text;
      for (const char* claim : {"exceeds the limit-equilibrium estimate", "conservative",
                                "dynamic loading", "as the checks predict"}) {
        EXPECT_EQ(text.find(claim), std::string::npos) << claim << " in: " << text;
      }
      EXPECT_EQ(text.find("assumes the soil at rest") != std::string::npos, passes && moved > 0.04)
          << text;
    }
  }
}

}  // namespace
}  // namespace sphwall
