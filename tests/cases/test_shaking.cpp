// Ground shaking (docs/method.md §28a) on a block with no soil (tests/scenes/wall_shaken.toml):
// in the frame of the moving ground the block slides relative to it exactly as the stick–slip
// equation of a rigid block with Coulomb friction says, integrated here independently; below
// μ g it does not slide. And an accelerogram file that cannot be used is refused before
// anything runs, naming its file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "contract/run_folder.hpp"
#include "run_command.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;
using testing::run_sphwall;

constexpr double kG = 9.81;  // m/s², the scene's 1 g
constexpr double kMu = 0.3;  // its base friction

// The scene's motion, eq. 28a.1 written again here: a sine of 2 Hz and two cycles from 0.1 s,
// tapered over half a cycle at each end.
double ground_acceleration(double t, double peak) {
  const double f = 2.0, duration = 1.0, taper = 0.25, tau = t - 0.1;
  if (tau < 0.0 || tau > duration) return 0.0;
  const double edge = std::min(tau, duration - tau);
  const double w = edge < taper ? 0.5 * (1.0 - std::cos(std::numbers::pi * edge / taper)) : 1.0;
  return peak * std::sin(2.0 * std::numbers::pi * f * tau) * w;
}

struct Series {
  std::vector<double> t, ground, dx;
};

Series read_series(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::size_t a = 0, b; a < line.size(); a = b + 1) {
    b = line.find(',', a);
    if (b == std::string::npos) b = line.size();
    names.push_back(line.substr(a, line.find('[', a) < b ? line.find('[', a) - a : b - a));
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t ct = column(contract::column::kTime);
  const std::size_t cg = column(contract::column::kGroundAccelerationX);
  const std::size_t cx = column(contract::wall_columns(0).dx);
  Series s;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = line.find(',', a);
      if (b == std::string::npos) b = line.size();
      v.push_back(std::strtod(line.c_str() + a, nullptr));
    }
    s.t.push_back(v.at(ct));
    s.ground.push_back(v.at(cg));
    s.dx.push_back(v.at(cx));
  }
  return s;
}

// The block's displacement relative to the ground at each of `times`: dv/dt = −a_g − μ g
// sign(v) while it slides, sticking when v returns to 0 and starting when |a_g| > μ g;
// midpoint steps of 1 μs (both directions, a free block).
std::vector<double> stick_slip(const std::vector<double>& times, double peak) {
  const double dt = 1e-6;
  double t = 0.0, v = 0.0, x = 0.0;
  std::vector<double> out;
  for (double until : times) {
    while (t + dt <= until + 1e-12) {
      const double a = -ground_acceleration(t + 0.5 * dt, peak);
      if (v == 0.0) {
        if (std::abs(a) > kMu * kG) v += (a - std::copysign(kMu * kG, a)) * dt;
      } else {
        const double next = v + (a - std::copysign(kMu * kG, v)) * dt;
        v = next * v < 0.0 ? 0.0 : next;
      }
      x += v * dt;
      t += dt;
    }
    out.push_back(x);
  }
  return out;
}

const fs::path kScene = testing::source_dir() / "tests" / "scenes" / "wall_shaken.toml";

// Peak 0.5 g against μ = 0.3: it slides 24 mm one way and back (measured 24.25 mm at the
// automatic contact period, 0.8 % off the equation). The displacement history within 1 % of
// its peak at every sample, and the ground's acceleration as the series records it.
TEST(Shaking, AboveItsFrictionTheBlockSlidesAsTheStickSlipEquationSays) {
  const fs::path out = testing::scratch_dir("shaking_slides");
  const auto run = run_sphwall("run " + kScene.string() + " -o " + out.string() + " --quiet");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const Series s = read_series(out / contract::kSeriesCsv);
  ASSERT_GT(s.t.size(), 100u);
  const std::vector<double> reference = stick_slip(s.t, 0.5 * kG);
  double peak = 0.0, deviation = 0.0;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    EXPECT_NEAR(s.ground[k], ground_acceleration(s.t[k], 0.5 * kG), 1e-6) << s.t[k];
    peak = std::max(peak, std::abs(reference[k]));
    deviation = std::max(deviation, std::abs(s.dx[k] - reference[k]));
  }
  ASSERT_GT(peak, 0.02);
  EXPECT_LT(deviation, 0.01 * peak) << "peak " << peak;
}

// A quasi-static stage that ends when the shaking starts (docs/method.md §15a-b) leaves the
// dynamic stage's stick-slip as the equation gives it, as closely as without it.
TEST(Shaking, AQuasiStaticStageBeforeTheShakingLeavesTheStickSlip) {
  const fs::path out = testing::scratch_dir("shaking_after_quasi_static");
  const auto run = run_sphwall("run " + kScene.string() + " -o " + out.string() +
                               " --quiet --set local_damping.until=0.1");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const Series s = read_series(out / contract::kSeriesCsv);
  const std::vector<double> reference = stick_slip(s.t, 0.5 * kG);
  double peak = 0.0, deviation = 0.0;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    peak = std::max(peak, std::abs(reference[k]));
    deviation = std::max(deviation, std::abs(s.dx[k] - reference[k]));
  }
  ASSERT_GT(peak, 0.02);
  EXPECT_LT(deviation, 0.01 * peak) << "peak " << peak;
}

// Peak 0.25 g: the inertia stays below μ g and the block does not slide (< 1 μm). The penalty
// contact creeps in proportion to its springs' period (the scene's header: 7.6 μm at its 1 ms),
// so this runs at 0.05 ms (measured 0.40 μm), to the end of the motion.
TEST(Shaking, BelowItsFrictionTheBlockDoesNotSlide) {
  const fs::path out = testing::scratch_dir("shaking_sticks");
  const auto run = run_sphwall("run " + kScene.string() + " -o " + out.string() +
                               " --quiet --set shaking.peak_acceleration=2.4525"
                               " --set walls.block.contact_period=5e-5 --set time.end=1.2");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const Series s = read_series(out / contract::kSeriesCsv);
  double moved = 0.0;
  for (double x : s.dx) moved = std::max(moved, std::abs(x));
  EXPECT_LT(moved, 1e-6);
}

// `sphwall check --limit-equilibrium` gives the seismic checks of a shaken scene before any
// run: K_AE, k_y and Newmark's displacement as a run's summary.json has them, to the last digit
// (both from run/seismic_summary); `--format text` prints them as a table.
TEST(Shaking, TheChecksWithoutARunAreTheRunsOwn) {
  const fs::path scene =
      testing::source_dir() / "cases" / "seismic" / "paper_wall_sine.toml";
  const auto check = run_sphwall("check --limit-equilibrium " + scene.string() +
                                 " --set sph.dx=0.4");
  ASSERT_EQ(check.exit_code, contract::kOk) << check.output;
  const auto printed = nlohmann::json::parse(check.output.substr(0, check.output.rfind(']') + 1));
  namespace sk = contract::summary::seismic;
  const auto& before = printed.at(0).at(contract::summary::kSeismic);
  const fs::path out = testing::scratch_dir("shaking_checks_without_a_run");
  const auto run = run_sphwall("run " + scene.string() + " -o " + out.string() +
                               " --quiet --set sph.dx=0.4 --set time.end=0.05");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const nlohmann::json summary = testing::read_summary(out);
  const auto& after = summary.at(contract::summary::kSeismic);
  for (const char* key : {sk::kThrustCoefficient, sk::kYieldCoefficient, sk::kNewmark,
                          sk::kHorizontalCoefficient, sk::kRichardsElms}) {
    ASSERT_TRUE(before.at(key).is_number()) << key;
    EXPECT_EQ(before.at(key).get<double>(), after.at(key).get<double>()) << key;
  }
  EXPECT_GT(before.at(sk::kYieldCoefficient).get<double>(), 0.0);
  const auto text = run_sphwall("check --limit-equilibrium --format text " + scene.string() +
                                " --set sph.dx=0.4");
  ASSERT_EQ(text.exit_code, contract::kOk) << text.output;
  EXPECT_NE(text.output.find("k_y under the active thrust"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("Newmark"), std::string::npos);
}

// A scene naming an accelerogram, beside it, with `text` as the file (none: no file).
fs::path scene_with_record(const std::string& name, const std::optional<std::string>& text) {
  const fs::path folder = testing::scratch_dir("shaking_bad/" + name);
  fs::create_directories(folder);
  std::ifstream in(kScene);
  std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  scene = scene.substr(0, scene.find("[shaking]")) +
          "[shaking]\nmotion = \"record\"\nfile = \"motion.csv\"\n";
  std::ofstream(folder / "scene.toml") << scene;
  if (text) std::ofstream(folder / "motion.csv") << *text;
  return folder;
}

// Each refused with exit 2 at FILE:LINE:COLUMN and the output folder never made.
TEST(Shaking, AnAccelerogramThatCannotBeUsedIsRefused) {
  struct Case {
    const char* name;
    std::optional<std::string> text;
    std::string at;  // "motion.csv:3:1" or the scene's key
    std::string says;
  };
  const Case cases[] = {
      {"missing", std::nullopt, "scene.toml:", "cannot read the accelerogram"},
      {"no_units", "time, acceleration\n0, 0\n1, 0.1\n", "motion.csv:1:1",
       "must declare both units"},
      {"bad_unit", "time [s], acceleration [furlongs]\n0, 0\n1, 0.1\n", "motion.csv:1:1",
       "must declare both units"},
      {"not_increasing", "# a record\ntime [s], acceleration [g]\n0, 0\n0.5, 0.1\n0.5, 0.2\n",
       "motion.csv:5:1", "times must increase"},
      {"nan", "time [s], acceleration [m/s^2]\n0, 0\n0.01, nan\n", "motion.csv:3:7",
       "is not a finite number"},
      {"one_sample", "time [ms], acceleration [gal]\n0, 1\n", "motion.csv:2:1",
       "two samples or more"},
      {"one_column", "time [s], acceleration [g]\n0 0\n", "motion.csv:2:1",
       "two comma-separated columns"}};
  for (const Case& c : cases) {
    const fs::path folder = scene_with_record(c.name, c.text);
    const fs::path out = folder / "out";
    const auto run =
        run_sphwall("run " + (folder / "scene.toml").string() + " -o " + out.string());
    EXPECT_EQ(run.exit_code, contract::kBadInput) << c.name << ": " << run.output;
    EXPECT_NE(run.output.find(c.at), std::string::npos) << c.name << ": " << run.output;
    EXPECT_NE(run.output.find(c.says), std::string::npos) << c.name << ": " << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

// A well-formed record runs: a half-sine pulse in g and ms, read, resampled and applied.
TEST(Shaking, ARecordInGAndMillisecondsDrivesTheRun) {
  std::string text = "time [ms], acceleration [g]\n";
  for (int k = 0; k <= 50; ++k) {
    text += std::to_string(10 * k) + ", " +
            std::to_string(0.6 * std::sin(std::numbers::pi * k / 50.0)) + "\n";
  }
  const fs::path folder = scene_with_record("good", text);
  const fs::path out = folder / "out";
  const auto run = run_sphwall("run " + (folder / "scene.toml").string() + " -o " + out.string() +
                               " --quiet --set shaking.start=0.1");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const Series s = read_series(out / contract::kSeriesCsv);
  double largest = 0.0;
  for (double a : s.ground) largest = std::max(largest, std::abs(a));
  EXPECT_NEAR(largest, 0.6 * 9.80665, 0.01 * 0.6 * 9.80665);  // the pulse's peak, in g
  double moved = 0.0;
  for (double x : s.dx) moved = std::max(moved, std::abs(x));
  EXPECT_GT(moved, 1e-3);  // 0.6 g for 0.5 s against μ g = 0.3 g: it slides
}

}  // namespace
}  // namespace sphwall
