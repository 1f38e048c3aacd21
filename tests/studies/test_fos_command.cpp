// `sphwall fos`: bad input refused before anything runs; the report of a search folder whose
// trials are fakes (summary.json files written by the test, as the trials of a threshold at
// F* = 1.4321 would leave them); and the command end to end on tests/scenes/fos_slope.toml: a
// search, a rerun that skips every decided trial, and the next round's job list.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "contract/run_folder.hpp"
#include "core/atomic_file.hpp"
#include "report/browser_check.hpp"
#include "report/report_checks.hpp"
#include "run_command.hpp"
#include "studies/fos_manifest.hpp"
#include "studies/fos_search.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;
namespace keys = contract::summary;
namespace fos = contract::fos;
using nlohmann::json;
using testing::run_sphwall;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

fs::path scene(const std::string& name) {
  return testing::source_dir() / "tests" / "scenes" / (name + ".toml");
}

// ---- Bad input: exit 2, nothing run --------------------------------------------------------

TEST(FosCommand, ASceneWithoutFosTableIsRefusedNamingTheTableToAdd) {
  const fs::path out = testing::scratch_dir("fos/no_table") / "out";
  const auto r = run_sphwall("fos " + scene("tiny_block").string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, contract::kBadInput) << r.output;
  EXPECT_NE(r.output.find("tiny_block.toml:1:1: error: the scene has no [fos] table"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("add a [fos] table"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written for a refused scene";
}

// A [fos] table without a monitoring point makes no trial (docs/method.md §24): refused at the
// table's line, nothing written.
TEST(FosCommand, AFosTableWithoutMonitoringPointIsRefused) {
  const fs::path out = testing::scratch_dir("fos/no_monitor") / "out";
  const auto r = run_sphwall("fos " + scene("fos_slope").string() + " -o " + out.string() +
                             " --set fos.monitor=[]");
  EXPECT_EQ(r.exit_code, contract::kBadInput) << r.output;
  EXPECT_NE(r.output.find("fos_slope.toml:42:1: error: the [fos] table names no monitoring point"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FosCommand, ARangeThatIsNotTwoIncreasingPositiveFactorsIsRefused) {
  const fs::path dir = testing::scratch_dir("fos/bad_range");
  for (const std::string range : {"3.0,1.0", "0,2", "-1,2", "1.0", "1,2,3", "1,x", "1,1"}) {
    const auto r = run_sphwall("fos " + scene("fos_slope").string() + " -o " +
                               (dir / "out").string() + " --range " + range);
    EXPECT_EQ(r.exit_code, contract::kBadInput) << range << "\n" << r.output;
    EXPECT_NE(r.output.find("--range '" + range + "'"), std::string::npos) << r.output;
  }
  for (const std::string tolerance : {"0", "-0.01"}) {
    const auto r = run_sphwall("fos " + scene("fos_slope").string() + " -o " +
                               (dir / "out").string() + " --tolerance " + tolerance);
    EXPECT_EQ(r.exit_code, contract::kBadInput) << tolerance << "\n" << r.output;
    EXPECT_NE(r.output.find("--tolerance"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// ---- The report of a search folder with fake trials ----------------------------------------

constexpr double kThreshold = 1.4321;

// A trial's summary.json as the solver side writes it (contract::summary::reduction), for a
// block whose monitored corner moves by 1 mm at F = 1 and ten times more once it fails.
json fake_summary(double factor, bool failed) {
  namespace r = keys::reduction;
  const double moved = failed ? 0.05 * factor : 0.001 * factor;
  json s = {{keys::kStatus, keys::status::kCompleted},
            {keys::kTitle, "fake slope"},
            {keys::kWallSeconds, 2.0 + factor},
            {keys::kStrengthReduction,
             {{r::kFactor, factor},
              {r::kMaterials, {"sand"}},
              {r::kReduceTime, 0.5},
              {r::kRampTime, 0.1},
              {r::kWindow, 0.2},
              {r::kGrowthLimit, 0.002},
              {r::kWallSlidingLimit, 0.01},
              {r::kWallTiltLimit, 1.0},
              {r::kMonitorDisplacement, moved},
              {r::kMonitorGrowth, failed ? 0.02 : 0.0001},
              {r::kWallDisplacement, moved / 2},
              {r::kWallTilt, failed ? 2.5 : 0.05},
              {r::kFailed, failed},
              {r::kDecidedBy, failed ? r::decided::kMonitorGrowth : r::decided::kAtRest},
              {r::kDecision, failed ? "the monitor moved 20 mm in the last 0.2 s, more than 2 mm"
                                    : "the monitor moved 0.1 mm in the last 0.2 s, within 2 mm"}}},
            {keys::kDesignChecks,
             {{keys::design::kStatus, keys::design::status::kComputed},
              {keys::design::kSlidingFactor, 1.8},
              {keys::design::kOverturningFactor, "inf"},
              {keys::design::kSlopeFactor, 1.35},
              {keys::design::kDesignGravity, 9.81},
              {keys::design::kSlope, {{keys::design::slope::kMethod, "circle"}}},
              // Bui's constants at ψ = 0 for φ = 30°, c = 10 kPa: φ' = 28.71°, c' = 9.487 kPa
              // (docs/method.md §8a).
              {keys::design::kSoilStrength,
               {{keys::design::strength::kMatch, "associated"},
                {keys::design::strength::kFrictionAngle, 28.7105},
                {keys::design::strength::kCohesion, 9486.8},
                {keys::design::strength::kSceneFrictionAngle, 30.0},
                {keys::design::strength::kSceneCohesion, 1e4},
                {keys::design::strength::kDiffersFromScene, true}}}}}};
  if (factor == 3.0) {  // the largest trial stopped with a numerical failure (exit 3)
    s = {{keys::kStatus, keys::status::kNumericalFailure},
         {keys::kTitle, "fake slope"},
         {keys::kWallSeconds, 1.5},
         {keys::kFailure, "step 812: particle 17 left the domain"}};
  }
  return s;
}

// The search run with fake trials that write their summaries into `folder`; fos.json written.
json fake_search(const fs::path& folder, const FosSearchSettings& settings,
                 const std::function<bool(double)>& fails, double dx = 0.0,
                 double coarser_dx = 0.0) {
  FosRecord record{"fake_slope.toml", {"sph.dx=0.05"}, settings, {}, {}};
  record.dx = dx;
  record.coarser_dx = coarser_dx;
  record.search = run_fos_search(settings, [&](const std::vector<double>& factors) {
    std::vector<bool> failed;
    for (double f : factors) {
      const fs::path trial = folder / fos_trial_path(f);
      fs::create_directories(trial);
      write_text_atomically(trial / contract::kSummary, fake_summary(f, fails(f)).dump(2));
      failed.push_back(fails(f));
    }
    return failed;
  });
  const json manifest = fos_manifest(record, folder);
  write_text_atomically(folder / contract::kFosManifest, manifest.dump(2));
  return manifest;
}

void expect_report_numbers_match(const fs::path& folder, int at_least) {
  const std::string html = testing::read_text(folder / contract::kReport);
  for (const auto& p : testing::misplaced_cells(html)) ADD_FAILURE() << p;
  int numbers = 0, values = 0;
  for (const auto& p :
       testing::mismatched_cells(folder, testing::report_cells(html), numbers, values))
    ADD_FAILURE() << p;
  EXPECT_GE(numbers, at_least);
  for (const auto& r : testing::relative_references(html)) EXPECT_TRUE(fs::exists(folder / r)) << r;
}

TEST(FosReport, AFakeSearchsReportShowsTheFactorItsTrialsAndTheirFilesNumbers) {
  const fs::path dir = testing::scratch_dir("fos/fake_report");
  FosSearchSettings settings;
  settings.jobs = 3;
  const json m = fake_search(dir, settings, [](double f) { return f >= kThreshold; });
  // Three jobs bracket F* in 4 rounds of 3 trials (tests/studies/test_fos_search.cpp).
  ASSERT_EQ(m[fos::kStatus], fos::status::kFound) << m.dump(2);
  ASSERT_EQ(m[fos::kTrials].size(), 12u);
  EXPECT_NEAR(m[fos::kFos].get<double>(), kThreshold, 0.01);
  EXPECT_EQ(m[fos::kLimitEquilibrium][fos::limit::kSlidingFactor], 1.8);
  EXPECT_EQ(m[fos::kLimitEquilibrium][fos::limit::kSlopeMethod], "circle");
  EXPECT_EQ(m[fos::kLimitEquilibrium][fos::limit::kSource], "trials/F_0.5000/summary.json");
  EXPECT_EQ(m[fos::kLimitEquilibrium][fos::limit::kSoilStrength][keys::design::strength::kMatch],
            "associated");
  // F = 3.0 stopped with a numerical failure: a failed trial decided by it.
  const json& last = m[fos::kTrials][2];
  EXPECT_EQ(last[fos::trial::kFactor], 3.0);
  EXPECT_EQ(last[fos::trial::kFailed], true);
  EXPECT_EQ(last[fos::trial::kDecidedBy], keys::reduction::decided::kNumericalFailure);
  // 12 trials' wall times: 2 + F each, but 1.5 s for F = 3.0.
  double total = 0.0;
  for (const auto& t : m[fos::kTrials]) total += t[fos::trial::kWallSeconds].get<double>();
  EXPECT_DOUBLE_EQ(m[fos::kTotalWallSeconds].get<double>(), total);

  const auto first = run_sphwall("report " + dir.string());
  ASSERT_EQ(first.exit_code, contract::kOk) << first.output;
  // The first failing trial's last frame, once its folder has frames.
  const std::string failing = contract::fos_trial_folder(m[fos::kBracket][fos::bracket::kFailing]);
  const fs::path frames = dir / contract::kFosTrialsFolder / failing / contract::kFramesFolder;
  fs::create_directories(frames);
  for (const char* frame : {"frame_000001.png", "frame_000002.png"}) {
    fs::copy_file(dir / contract::kPlotsFolder / contract::kFosCurvePlot, frames / frame);
  }
  const auto r = run_sphwall("report " + dir.string());
  ASSERT_EQ(r.exit_code, contract::kOk) << r.output;
  const std::string html = testing::read_text(dir / contract::kReport);
  // The first table, under the title, holds the factor and its bracket from fos.json; the
  // first paragraph states them in words.
  const auto outcome = html.find("<p class=\"outcome\">The factor of safety is F = ");
  ASSERT_NE(outcome, std::string::npos) << html;
  const auto first_table = html.find("<table");
  ASSERT_NE(first_table, std::string::npos);
  EXPECT_LT(html.find("</header>"), first_table);
  EXPECT_LT(first_table, outcome) << "the headline table comes before the sentences";
  const auto headline = testing::report_cells(
      html.substr(first_table, html.find("</table>", first_table) - first_table));
  std::set<std::string> keys_shown;
  for (const auto& c : headline) {
    if (c.css_class == "num") {
      EXPECT_EQ(c.source, contract::kFosManifest) << c.key;
      keys_shown.insert(c.key);
    }
  }
  for (const std::string& key : {std::string(fos::kFos), std::string("bracket.standing"),
                                std::string("bracket.failing"), std::string("bracket.width"),
                                std::string("limit_equilibrium.slope_factor")}) {
    EXPECT_TRUE(keys_shown.count(key)) << key;
  }
  // The factor's verdict: the search's status.
  bool found = false;
  for (const auto& c : headline) found = found || (c.css_class == "text verdict pass" && c.text == "found");
  EXPECT_TRUE(found);
  EXPECT_NE(html.find("src=\"plots/fos_curve.png\""), std::string::npos);
  // The checks' strength: the run's soil's, beside the scene's.
  EXPECT_NE(html.find("before reduction): φ = 28.71°, c = 9.487 kPa"), std::string::npos);
  EXPECT_NE(html.find("src=\"trials/" + failing + "/frames/frame_000002.png\""), std::string::npos)
      << "the last frame of the smallest failing trial";
  EXPECT_NE(html.find("(numerical_failure): the run stopped with a numerical failure: step 812"),
            std::string::npos);
  EXPECT_EQ(count(html, "data-column=\"decided_by\">at_rest"), 9u);  // 12 trials, 3 fail
  EXPECT_NE(html.find("∞"), std::string::npos) << "the overturning factor without thrust";
  // Per trial: F, round, monitor displacement and growth, wall |Δx| and |Δθ|, wall time (7;
  // the F = 3.0 trial that stopped has no figures but its F, round and time: 4 fewer), the
  // search's 7 rows, 3 limit-equilibrium numbers (F_t is ∞), 6 criterion rows, the total time.
  expect_report_numbers_match(dir, 12 * 7 - 4 + 7 + 3 + 6 + 1);

  const fs::path shot = fs::path(SPHWALL_TEST_OUTPUT_DIR) / "screenshots" / "fos_report.png";
  const auto browser = testing::load_in_chromium(dir / contract::kReport, shot);
  testing::expect_clean_load(browser, dir);
}

// The companion search at 2 dx (DIR/coarser/, `--coarser 2`) stands beside this one: fos.json
// copies its factor, bracket and time, and the report says how far the factor moved between
// the two and how much longer the finer took, from those numbers (here F* = 1.4321 against
// 1.5: by 1.4321 − 1.5 = −0.068, −4.5 %, each to the bracket's resolution).
TEST(FosReport, TheCoarserSearchStandsBesideThisOneWithTheFactorsChangeAndTheTimeRatio) {
  const fs::path dir = testing::scratch_dir("fos/coarser_report");
  FosSearchSettings settings;
  settings.jobs = 3;
  const json coarse = fake_search(dir / fos::kCoarserFolder, settings,
                                  [](double f) { return f >= 1.5; }, 0.1);
  const json m =
      fake_search(dir, settings, [](double f) { return f >= kThreshold; }, 0.05, 0.1);
  const json& c = m[fos::kCoarser];
  ASSERT_TRUE(c.is_object()) << m.dump(2);
  EXPECT_EQ(c[fos::coarser::kStatus], fos::status::kFound);
  EXPECT_EQ(c[fos::coarser::kFos], coarse[fos::kFos]);
  EXPECT_EQ(c[fos::coarser::kTotalWallSeconds], coarse[fos::kTotalWallSeconds]);
  EXPECT_EQ(c[fos::coarser::kTrialCount], coarse[fos::kTrials].size());
  EXPECT_DOUBLE_EQ(m[fos::kDx].get<double>(), 0.05);
  EXPECT_NEAR(coarse[fos::kFos].get<double>(), 1.5, 0.01);

  ASSERT_EQ(run_sphwall("report " + dir.string()).exit_code, contract::kOk);
  const std::string html = testing::read_text(dir / contract::kReport);
  const double fine = m[fos::kFos].get<double>(), rough = coarse[fos::kFos].get<double>();
  const std::string moved = fmt::format(
      "From dx = 0.1 m to 0.05 m the factor moved by {:+.4f} ({:+.1f} %)", fine - rough,
      100.0 * (fine - rough) / rough);
  EXPECT_NE(html.find(moved), std::string::npos) << html;
  EXPECT_NE(html.find(fmt::format("the finer search took {:.1f} times as long",
                                  m[fos::kTotalWallSeconds].get<double>() /
                                      coarse[fos::kTotalWallSeconds].get<double>())),
            std::string::npos);
  EXPECT_NE(html.find("href=\"coarser/report.html\""), std::string::npos);
}

TEST(FosReport, ANonMonotonicOutcomeIsNamedInFosJsonAndTheReport) {
  const fs::path dir = testing::scratch_dir("fos/non_monotonic");
  FosSearchSettings settings;
  settings.jobs = 3;
  // The trial at F = 0.8125 (round 2) fails below the standing ones at 1.125 and up.
  const json m =
      fake_search(dir, settings, [](double f) { return f >= kThreshold || f == 0.8125; });
  ASSERT_EQ(m[fos::kNonMonotonic].size(), 1u) << m.dump(2);
  EXPECT_EQ(m[fos::kNonMonotonic][0][fos::disagreement::kFailing], 0.8125);
  EXPECT_EQ(m[fos::kNonMonotonic][0][fos::disagreement::kStanding],
            m[fos::kBracket][fos::bracket::kStanding]);
  ASSERT_EQ(run_sphwall("report " + dir.string()).exit_code, contract::kOk);
  const std::string html = testing::read_text(dir / contract::kReport);
  EXPECT_NE(
      html.find("not monotonic in F: the trial at F = 0.8125 failed although the one at F = " +
                fmt::format("{:.4f}", m[fos::kBracket][fos::bracket::kStanding].get<double>()) +
                " stood"),
      std::string::npos)
      << html;
}

TEST(FosReport, ARangeWhoseLowEndFailsSaysSoWithItsNumbers) {
  const fs::path dir = testing::scratch_dir("fos/low_fails");
  FosSearchSettings settings;
  settings.low = 0.8;
  settings.high = 2.0;
  const json m = fake_search(dir, settings, [](double) { return true; });
  EXPECT_EQ(m[fos::kStatus], fos::status::kLowFails);
  EXPECT_TRUE(m[fos::kFos].is_null());
  ASSERT_EQ(run_sphwall("report " + dir.string()).exit_code, contract::kOk);
  const std::string html = testing::read_text(dir / contract::kReport);
  EXPECT_NE(html.find("No factor of safety in the range 0.8000–2.0000: the smallest factor tried, "
                      "F_lo = 0.8000, already fails"),
            std::string::npos)
      << html;
  expect_report_numbers_match(dir, 2 * 7);
}

// ---- End to end, with the solver's [fos] table ---------------------------------------------

// Skips the test while `sphwall run` does not know the key fos.factor (the solver side).
// Round 1 at F = 0.5 and 3.0; with a tolerance of 1.0 and two jobs, round 2 puts F = 1.3333 and
// 2.1667 in a bracket 2.5 wide, whose thirds are 0.8333 wide: two rounds of two trials at most.
std::string small_search(const fs::path& out) {
  return "fos " + scene("fos_slope").string() + " -o " + out.string() +
         " --tolerance 1.0 --jobs 2 --threads 1 --coarser 0";
}

TEST(FosCommandEndToEnd, ASearchWritesItsTrialsFosJsonAndReportAndARerunSkipsThem) {
  const fs::path out = testing::scratch_dir("fos/end_to_end") / "out";
  const auto first = run_sphwall(small_search(out));
  ASSERT_TRUE(first.exit_code == contract::kOk || first.exit_code == contract::kNumericalFailure)
      << first.output;
  const json m = json::parse(testing::read_text(out / contract::kFosManifest));
  ASSERT_GE(m[fos::kTrials].size(), 2u) << m.dump(2);
  for (const auto& t : m[fos::kTrials]) {
    EXPECT_TRUE(t[fos::trial::kFailed].is_boolean()) << t.dump(2);
    EXPECT_TRUE(fs::exists(out / t[fos::trial::kFolder].get<std::string>() / contract::kSummary));
  }
  EXPECT_EQ(m[fos::kTrials][0][fos::trial::kFolder], "trials/F_0.5000");
  EXPECT_EQ(first.exit_code == contract::kOk, m[fos::kStatus] == fos::status::kFound) << m.dump(2);
  expect_report_numbers_match(out, static_cast<int>(m[fos::kTrials].size()) * 3);
  // A trial failed (F = 3 at least): its slip surface is drawn from its particle frames.
  if (m[fos::kBracket].is_object()) {
    EXPECT_TRUE(fs::exists(out / contract::kPlotsFolder / contract::kFosSlipSurfacePlot));
    EXPECT_NE(testing::read_text(out / contract::kReport)
                  .find(std::string("src=\"plots/") + contract::kFosSlipSurfacePlot + "\""),
              std::string::npos);
  }

  const auto second = run_sphwall(small_search(out));
  EXPECT_EQ(second.exit_code, first.exit_code) << second.output;
  EXPECT_EQ(count(second.output, "already decided, skipped"), m[fos::kTrials].size())
      << second.output;
  EXPECT_EQ(count(second.output, "fos: started "), 0u) << second.output;
}

TEST(FosCommandEndToEnd, EmitWritesTheFirstRoundsJobsAndARerunContinuesFromThem) {
  const fs::path out = testing::scratch_dir("fos/emit") / "out";
  const auto emitted = run_sphwall(small_search(out) + " --emit parallel");
  ASSERT_EQ(emitted.exit_code, contract::kOk) << emitted.output;
  const std::string jobs = testing::read_text(out / contract::kJobList);
  EXPECT_EQ(count(jobs, "\n"), 2u) << jobs;  // round 1: F_lo and F_hi
  EXPECT_EQ(count(jobs, "--set fos.factor=0.5000"), 1u) << jobs;
  EXPECT_EQ(count(jobs, "--set fos.factor=3.0000"), 1u) << jobs;
  EXPECT_FALSE(fs::exists(out / "trials" / "F_0.5000" / contract::kSummary)) << "must not run";
  const json waiting = json::parse(testing::read_text(out / contract::kFosManifest));
  EXPECT_EQ(waiting[fos::kStatus], fos::status::kSearching);
  // Run the job list here, as a cluster would; the rerun takes them as decided.
  std::istringstream lines(jobs);
  for (std::string line; std::getline(lines, line);) {
    std::system(("OMP_NUM_THREADS=1 " + line + " > /dev/null 2>&1").c_str());
  }
  // The next round's jobs (exit 0), or the search's end when round 1 already decided it (exit
  // 3: F_lo failed or F_hi stood).
  const auto next = run_sphwall(small_search(out) + " --emit parallel");
  ASSERT_TRUE(next.exit_code == contract::kOk || next.exit_code == contract::kNumericalFailure)
      << next.output;
  EXPECT_EQ(count(next.output, "already decided, skipped"), 2u) << next.output;
}

}  // namespace
}  // namespace sphwall
