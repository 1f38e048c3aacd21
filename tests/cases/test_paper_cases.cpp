// The cases of cases/paper/ (the paper's regime redesigned by limit equilibrium: at 3 g the
// μ = 0.3 wall stands under the active thrust, F_s = 1.61, but not under the at-rest thrust the
// run starts from, F_s0 = 0.945; their headers, docs/method.md §22a) run at dx = 0.2 m, 1,900
// soil particles, against the results Yang et al. 2024 publish (Processes 12(2) 411, section 3,
// Figures 5–13; docs/method.md §19). The published numbers are written here, not read from the
// scenes.
//
// What the runs reproduce, and is asserted: at 1 g the wall holds; on the ramp the μ = 0.3 wall
// moves a few millimetres and comes to rest, its thrust nearer the at-rest state than the
// active one; the lower the base friction the further it goes, μ = 0.1 sliding on with its
// thrust at the active state; with sliding prevented, the narrower the base the more the wall
// tilts. What they do not reproduce, and is not asserted: the magnitudes (measured at dx 0.2 m,
// the load advanced in equilibrium: 5.4 mm, 33 mm and 1.9 m against 1.43, 0.21 and 2.59 mm; tilts
// 0.093°, 0.364° and 1.9° at 4 s, still tilting, against 2.70°, 3.59° and 4.61°;
// docs/validation.md, "Advanced in equilibrium").
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "run_command.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

// Yang et al. 2024, section 3: final wall displacement after the 1 g → 3 g ramp, mm.
constexpr double kPaperDisplacementMu030 = 1.43;  // "at rest after 0.84 s"
constexpr double kPaperDisplacementMu020 = 0.21;
constexpr double kPaperDisplacementMu010 = 2.59;  // "at 6.1 s, with a slight overturning trend"
// Tilt with sliding prevented, base 0.9, 0.8 and 0.7 times the original width, degrees.
constexpr double kPaperTilt090 = 2.70;
constexpr double kPaperTilt080 = 3.59;
constexpr double kPaperTilt070 = 4.61;
// The wall's height (the case files): 8 m. A translation of 0.001 H mobilises the active state
// behind a wall (Clough & Duncan 1991, dense sand 0.001 H; clays need more): less is "held".
constexpr double kWallHeightM = 8.0;

// Each test runs into a folder of its own (paper/TEST/CASE): ctest runs the tests of this file
// side by side, and two of them run the same case.
nlohmann::json run_paper_case(const std::string& name, const std::string& more = "") {
  const auto file = testing::source_dir() / "cases" / "paper" / (name + ".toml");
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto out = testing::scratch_dir("paper/" + test + "/" + name);
  const auto result = testing::run_sphwall("run " + file.string() + " -o " + out.string() +
                                           " --quiet --set sph.dx=0.2" + more);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return testing::read_summary(out);
}

double displacement_mm(const nlohmann::json& s) {
  return 1000.0 * s["wall"]["final_displacement_x_m"].get<double>();
}

bool slope_failed(const nlohmann::json& s) {
  return !s["simulated_onsets"]["slope_failure"].is_null();
}

// The paper: at 1 g with μ = 0.3 the wall does not translate (limit equilibrium: F_s = 5.17 under
// the active thrust; at rest F_s0 = 0.945, so it moves in the settling second, before the gauges'
// zero). Ours moves less than 0.001 H after the settling (measured 0.001 mm), does not tilt, and
// the slope stands.
TEST(PaperCases, AtOneGTheWallHolds) {
  const auto s = run_paper_case("at_rest_1g");
  ASSERT_EQ(s["status"], "completed");
  EXPECT_LT(1000.0 * s["wall"]["max_abs_displacement_x_m"].get<double>(),
            1000.0 * 0.001 * kWallHeightM);
  EXPECT_LT(s["wall"]["max_abs_tilt_deg"].get<double>(), 0.1);
  EXPECT_FALSE(slope_failed(s));
  EXPECT_TRUE(s.contains("design_checks"));
}

// The position of the run's thrust between the active (0) and at-rest (1) thrusts when g first
// reaches 3 g (design_checks.thrust_along_run, docs/method.md §22a).
double position_at_design_gravity(const nlohmann::json& s) {
  const auto& along = s["design_checks"]["thrust_along_run"];
  EXPECT_FALSE(along.empty());
  return along.back()["position_active_0_at_rest_1"].get<double>();
}

// The paper: with μ = 0.3 on the ramp the wall translates and comes to rest (1.43 mm, its velocity
// back to zero 0.84 s after). The checks: it must move (F_s0 = 0.945 < 1) and can stop (F_s =
// 1.61 at 3 g). Ours moves forward by less than 0.01 H (measured 5.4 mm), comes to rest before
// the end of the run (measured from 2.34 s), and its thrust at 3 g lies nearer the at-rest state
// than the active one (measured 0.89 of the way): the soil barely yields.
TEST(PaperCases, TheCentrifugeWallMovesAndComesToRest) {
  const auto s = run_paper_case("ramp_3g");
  ASSERT_EQ(s["status"], "completed");
  EXPECT_GT(displacement_mm(s), 0.0);
  EXPECT_LT(displacement_mm(s), 1000.0 * 0.01 * kWallHeightM);
  ASSERT_TRUE(s["wall"].contains("rest_time_s"));
  EXPECT_LT(s["wall"]["rest_time_s"].get<double>(), s["simulated_time"].get<double>());
  EXPECT_GT(position_at_design_gravity(s), 0.5);
  EXPECT_FALSE(slope_failed(s));
}

// The lower the base friction the further the wall goes, as the paper's μ = 0.1 wall goes further
// than its μ = 0.3 one (2.59 > 1.43 mm); its μ = 0.2 figure (0.21 mm) falls outside its own trend
// and the Coulomb base's, which ours follows (measured 5.4 < 33 mm < 1.9 m). μ = 0.2 (F_s 1.075
// at 3 g, within the run's excess over the wedge's active thrust) is still moving at the end,
// faster than μ = 0.3 (measured 0.24 against 0.0001 mm/s); μ = 0.1 (F_s 0.537) slides on beyond
// 0.1 H with its thrust at the active state (position −0.32). The checks' F_s = μ (G + E_v)/E_h
// (§19) scales with μ, and the overturning factor does not depend on it.
TEST(PaperCases, DisplacementGrowsAsBaseFrictionDrops) {
  const auto mu030 = run_paper_case("ramp_3g");
  const auto mu020 = run_paper_case("ramp_3g_mu020");
  const auto mu010 = run_paper_case("ramp_3g_mu010");
  for (const auto* s : {&mu030, &mu020, &mu010}) ASSERT_EQ((*s)["status"], "completed");
  EXPECT_EQ(displacement_mm(mu010) > displacement_mm(mu030),
            kPaperDisplacementMu010 > kPaperDisplacementMu030);
  static_assert(kPaperDisplacementMu020 < kPaperDisplacementMu030);  // the paper's outlier
  EXPECT_LT(displacement_mm(mu030), displacement_mm(mu020));
  EXPECT_LT(displacement_mm(mu020), displacement_mm(mu010));
  const auto speed = [](const nlohmann::json& s) {
    return std::abs(s["wall"]["final_velocity_x_m_per_s"].get<double>());
  };
  EXPECT_GT(speed(mu020), speed(mu030));
  EXPECT_GT(displacement_mm(mu010), 1000.0 * 0.1 * kWallHeightM);
  EXPECT_LT(position_at_design_gravity(mu010), 0.5);
  const auto fs = [](const nlohmann::json& s) {
    return s["design_checks"]["sliding_factor"].get<double>();
  };
  EXPECT_NEAR(fs(mu030) / fs(mu010), 0.3 / 0.1, 1e-9);
  EXPECT_NEAR(fs(mu020) / fs(mu010), 0.2 / 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(mu030["design_checks"]["overturning_factor"].get<double>(),
                   mu010["design_checks"]["overturning_factor"].get<double>());
}

// With sliding prevented the wall leans forward, the more the narrower its base, as the paper's
// 2.70° < 3.59° < 4.61°. The checks (reference wall b = 2.6 m): F_t = 2.37, 1.89, 1.46, 1.09
// under the active thrust at 3 g, 1.14, 0.909, 0.704, 0.526 at rest. Measured at dx 0.2 m, the
// load advanced in equilibrium: 0.046°, 0.093° and 0.364° at 6 s for b, 0.9 b and 0.8 b, and
// 0.7 b, run to 4 s, 1.9° and still moving (its margin 1.09 lies within the run's excess over
// the wedge's thrust).
TEST(PaperCases, TiltGrowsAsTheBaseNarrows) {
  double previous_tilt = -1.0;
  double previous_ft = 1e30;
  for (const auto& [name, more] :
       {std::pair{"base_width_100", ""}, std::pair{"base_width_090", ""},
        std::pair{"base_width_080", ""}, std::pair{"base_width_070", " --set time.end=4.0"}}) {
    const auto s = run_paper_case(name, more);
    ASSERT_EQ(s["status"], "completed") << name;
    const double tilt = s["wall"]["max_abs_tilt_deg"];
    EXPECT_GT(s["wall"]["final_tilt_deg"].get<double>(), 0.0) << name;  // forward
    EXPECT_GT(tilt, previous_tilt) << name;
    previous_tilt = tilt;
    const double ft = s["design_checks"]["overturning_factor"];
    EXPECT_LT(ft, previous_ft) << name;
    previous_ft = ft;
  }
  static_assert(kPaperTilt090 < kPaperTilt080 && kPaperTilt080 < kPaperTilt070);
}

}  // namespace
}  // namespace sphwall
