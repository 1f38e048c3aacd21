// The cases of cases/paper/ (the paper's regime by limit equilibrium: the slope stands at 3 g,
// the μ = 0.3 wall reaches its sliding limit at 2.95 g; their headers) run at dx = 0.2 m,
// 1,900 soil particles, against the results Yang et al. 2024 publish (Processes 12(2) 411,
// section 3, Figures 5–13; docs/method.md §19). The published numbers are written here, not read
// from the scenes.
//
// What the runs reproduce, and is asserted: at 1 g the wall holds; on the ramp the slope stands
// while the wall is pushed forward, the further the lower the base friction; with sliding
// prevented, the walls whose overturning limit lies on the ramp (0.8 b, 0.7 b) tip over and the
// full width does not.
// What they do not reproduce, and is not asserted: the magnitudes. The soil starts at rest
// (K0), and the run's thrust at 1 g is 2.7 times the active thrust of limit equilibrium (80
// against 30 kN/m, README "Paper cases"), so each wall is at its friction limit from the start
// and keeps sliding once g passes the critical 2.95 g: 0.95, 3.7 and 7.4 m (μ = 0.3, 0.2, 0.1)
// against 1.43, 0.21 and 2.59 mm; and 0.9 b tips over too, against the paper's 2.70°.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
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

nlohmann::json run_paper_case(const std::string& name, const std::string& more = "") {
  const auto file = testing::source_dir() / "cases" / "paper" / (name + ".toml");
  const auto out = testing::scratch_dir("paper/" + name);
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

// The paper: at 1 g with μ = 0.3 the wall does not translate (limit equilibrium: F_s = 3.23).
// Ours moves less than 0.001 H after the settling (measured 2.6 mm: the wall sits at its
// friction limit under the soil at rest and creeps, README), does not tilt, and the slope stands.
TEST(PaperCases, AtOneGTheWallHolds) {
  const auto s = run_paper_case("at_rest_1g");
  ASSERT_EQ(s["status"], "completed");
  EXPECT_LT(1000.0 * s["wall"]["max_abs_displacement_x_m"].get<double>(),
            1000.0 * 0.001 * kWallHeightM);
  EXPECT_LT(s["wall"]["max_abs_tilt_deg"].get<double>(), 0.1);
  EXPECT_FALSE(slope_failed(s));
  EXPECT_TRUE(s.contains("design_checks"));
}

// On the ramp every wall slides forward (limit equilibrium: critical g 2.95, 1.66 and 1.04 g for
// μ = 0.3, 0.2, 0.1, all on the ramp), by more than 0.001 H, and the lower the base friction the
// further, as the paper's μ = 0.1 wall goes further than its μ = 0.3 one (2.59 > 1.43 mm); its
// μ = 0.2 figure (0.21 mm) falls outside its own trend and the Coulomb base's, which ours
// follows (measured 0.95 < 3.7 < 7.4 m). The design checks' sliding factor F_s = μ (G + E_v)/E_h
// (§19) scales with μ, and the overturning factor does not depend on it. The μ = 0.3 slope
// stands while its wall slides (F_slope = 2.77 at 3 g): the wall, not the slope, fails.
TEST(PaperCases, DisplacementGrowsAsBaseFrictionDrops) {
  const auto mu030 = run_paper_case("ramp_3g");
  const auto mu020 = run_paper_case("ramp_3g_mu020");
  const auto mu010 = run_paper_case("ramp_3g_mu010");
  for (const auto* s : {&mu030, &mu020, &mu010}) {
    ASSERT_EQ((*s)["status"], "completed");
    EXPECT_GT(displacement_mm(*s), 1000.0 * 0.001 * kWallHeightM);  // forward
  }
  EXPECT_EQ(displacement_mm(mu010) > displacement_mm(mu030),
            kPaperDisplacementMu010 > kPaperDisplacementMu030);
  static_assert(kPaperDisplacementMu020 < kPaperDisplacementMu030);  // the paper's outlier
  EXPECT_LT(displacement_mm(mu030), displacement_mm(mu020));
  EXPECT_LT(displacement_mm(mu020), displacement_mm(mu010));
  const auto& onsets = mu030["simulated_onsets"];
  ASSERT_FALSE(onsets["wall_sliding"].is_null());
  EXPECT_LT(onsets["wall_sliding"]["gravity_g"].get<double>(), 3.0);
  const auto fs = [](const nlohmann::json& s) {
    return s["design_checks"]["sliding_factor"].get<double>();
  };
  EXPECT_NEAR(fs(mu030) / fs(mu010), 0.3 / 0.1, 1e-9);
  EXPECT_NEAR(fs(mu020) / fs(mu010), 0.2 / 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(mu030["design_checks"]["overturning_factor"].get<double>(),
                   mu010["design_checks"]["overturning_factor"].get<double>());
}

// With sliding prevented the wall leans forward, the more the narrower its base, as the paper's
// 2.70° < 3.59° < 4.61°. Limit equilibrium puts the overturning limit of 0.8 b and 0.7 b on the
// ramp (2.80 g, 2.17 g) and that of b beyond it (6.05 g): the narrow two tip over, the full width
// leans by less than 10° (measured 2.2°, still leaning at 6 s). 0.9 b (limit 3.84 g) tips over
// too (measured 89.9°), not asserted.
// Tipped over: past the tilt at which the wall's centre of mass passes over its toe, beyond which
// its own weight turns it further. For the case's wall (front vertical, height H = 8 m, base b,
// top b/2) the centre of mass lies 7b/18 behind the toe and 32/9 m above the base (a rectangle of
// width b/2 and a triangle of width b/2), so that tilt is atan(7b/18 / (32/9)): 9.93° for 0.8 b
// (1.6 m) and 8.71° for 0.7 b (1.4 m). The two narrow walls run to 4 s, by when they are past it
// (measured 21.2° and 46.1°, within 0.1° over three seeds of 1e-9 dx): they land on their face
// at 4.3–4.7 s, after which the debris flow round the fallen wall pinches pairs to below 0.01 dx
// and in one run of eight tore a particle below the density bound (exit 3 at 4.5 s; README,
// "Paper cases").
TEST(PaperCases, TiltGrowsAsTheBaseNarrows) {
  const auto full = run_paper_case("base_width_100");
  const auto ninety = run_paper_case("base_width_090");
  ASSERT_EQ(full["status"], "completed");
  ASSERT_EQ(ninety["status"], "completed");
  const double full_tilt = full["wall"]["max_abs_tilt_deg"];
  EXPECT_GT(full["wall"]["final_tilt_deg"].get<double>(), 0.0);  // forward
  EXPECT_LT(full_tilt, 10.0);
  EXPECT_GT(ninety["wall"]["max_abs_tilt_deg"].get<double>(), full_tilt);
  static_assert(kPaperTilt090 < kPaperTilt080 && kPaperTilt080 < kPaperTilt070);
  double previous_ft = ninety["design_checks"]["overturning_factor"];
  EXPECT_LT(previous_ft, full["design_checks"]["overturning_factor"].get<double>());
  for (const auto& [name, base_width] :
       {std::pair{"base_width_080", 1.6}, {"base_width_070", 1.4}}) {
    const auto s = run_paper_case(name, " --set time.end=4.0");
    ASSERT_EQ(s["status"], "completed") << name;
    const double over_the_toe =
        std::atan((7.0 * base_width / 18.0) / (32.0 / 9.0)) * 180.0 / std::numbers::pi;
    EXPECT_GT(s["wall"]["final_tilt_deg"].get<double>(), over_the_toe) << name;  // forward
    const double ft = s["design_checks"]["overturning_factor"];
    EXPECT_LT(ft, previous_ft) << name;
    previous_ft = ft;
  }
}

}  // namespace
}  // namespace sphwall
