// The report of one run: every number in its tables equals the one in the run's files, it is
// self-contained, it opens in headless Chromium with no error and every image decoded, and its
// movie plays there.
#include <gtest/gtest.h>

#include <cmath>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "browser_check.hpp"
#include "contract/run_folder.hpp"
#include "report_checks.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace fs = std::filesystem;
using testing::run_sphwall;

// A small run with a wall, design checks and validation figures (about 3 s): the earth-pressure
// case coarsened, with an overturning minimum this wall misses so that one check fails.
// ctest runs each test in its own process, possibly side by side: each makes its own run.
class CaseReport : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = testing::scratch_dir("report/case_" + test);
    const fs::path scene =
        testing::source_dir() / "cases" / "verification" / "wall_earth_pressure.toml";
    const auto run = run_sphwall("run " + scene.string() + " -o " + folder_.string() +
                                 " --quiet --report --set sph.dx=0.1 --set time.end=0.5"
                                 " --set design.overturning_minimum=99");
    ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
    html_ = testing::read_text(folder_ / contract::kReport);
    summary_ = nlohmann::json::parse(testing::read_text(folder_ / contract::kSummary));
  }

  fs::path folder_;
  std::string html_;
  nlohmann::json summary_;
};

TEST_F(CaseReport, EveryNumberInItsTablesEqualsTheRunsFiles) {
  const auto cells = testing::report_cells(html_);
  int numbers = 0, values = 0;
  const auto problems = testing::mismatched_cells(folder_, cells, numbers, values);
  for (const auto& p : problems) ADD_FAILURE() << p;
  // Design checks, wall, effects, run statistics, validation: dozens of numbers; every
  // parameter of scene.resolved.toml.
  EXPECT_GE(numbers, 60);
  EXPECT_GE(values, 50);
}

// The report of the first seed of a study with an ensemble of two (a small backfill against a
// wall, 0.02 s): the tables of a case report and the study's, with the ensemble's.
std::string ensemble_run_report() {
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const fs::path study = testing::scratch_dir("report/case_in_ensemble");
  const auto made = run_sphwall("study " + scene.string() + " --ensemble 2 -o " + study.string() +
                                " --quiet --set time.end=0.02");
  EXPECT_EQ(made.exit_code, contract::kOk) << made.output;
  const fs::path seed = study / contract::kEnsembleFolder / contract::ensemble_seed_folder(1);
  const auto reported = run_sphwall("report " + seed.string());
  EXPECT_EQ(reported.exit_code, contract::kOk) << reported.output;
  return testing::read_text(seed / contract::kReport);
}

// Every table's rows have as many cells as its header, each under the column that names it;
// so too in the report of an ensemble's run, whose study section has the ensemble's table.
TEST_F(CaseReport, EveryCellStandsUnderItsOwnHeader) {
  for (const auto& p : testing::misplaced_cells(html_)) ADD_FAILURE() << p;
  std::size_t tables = 0;
  for (auto at = html_.find("<table"); at != std::string::npos; at = html_.find("<table", at + 1)) ++tables;
  EXPECT_GE(tables, 8u);  // design checks, paper, validation, wall, effects, run, parameters
  const std::string ensemble = ensemble_run_report();
  ASSERT_NE(ensemble.find("<table class=\"numbers ensemble\">"), std::string::npos);
  for (const auto& p : testing::misplaced_cells(ensemble)) ADD_FAILURE() << "ensemble run: " << p;
}

// The check itself: the sweep table as it was (a status cell in each row but no status header)
// fails it twice a row, and a table whose cells stand in the wrong order fails it too.
TEST(TableStructure, AShiftedTableFails) {
  const std::string shifted =
      "<table><thead><tr><th data-column=\"variant\">variant</th>"
      "<th data-column=\"wall.final_displacement_x_m\">final u_x</th></tr></thead><tbody>"
      "<tr><th data-column=\"variant\">a</th><td class=\"text\" data-column=\"status\">completed</td>"
      "<td class=\"num\" data-key=\"wall.final_displacement_x_m\">1.0</td></tr></tbody></table>";
  const auto problems = testing::misplaced_cells(shifted);
  ASSERT_EQ(problems.size(), 2u);  // status under final u_x; three cells under two headers
  const std::string swapped =
      "<table><thead><tr><th data-column=\"a.x\">x</th><th data-column=\"a.y\">y</th></tr>"
      "</thead><tbody><tr><td class=\"num\" data-key=\"a.y\">1</td>"
      "<td class=\"num\" data-key=\"a.x\">2</td></tr></tbody></table>";
  EXPECT_EQ(testing::misplaced_cells(swapped).size(), 2u);
  const std::string right =
      "<table><thead><tr><th data-column=\"x\">x</th><th data-column=\"value\">v</th></tr>"
      "</thead><tbody><tr><td data-column=\"x\">1</td>"
      "<td class=\"num\" data-column=\"value\" data-key=\"q.r\">2</td></tr></tbody></table>";
  EXPECT_TRUE(testing::misplaced_cells(right).empty());
  EXPECT_EQ(testing::misplaced_cells("<table><tr><td>1</td></tr></table>").size(), 1u);  // no header
}

TEST_F(CaseReport, ShowsEverySectionAReviewerNeeds) {
  for (const char* id : {"outcome", "motion", "plots", "limit-equilibrium", "validation", "wall",
                         "effects", "run", "parameters", "files"}) {
    EXPECT_NE(html_.find(std::string("<section id=\"") + id + "\""), std::string::npos) << id;
  }
  EXPECT_NE(html_.find("src=\"frames/key_panel.png\""), std::string::npos);
  // The speed panel and, below it, the plastic strain's, where the shear bands form.
  EXPECT_NE(html_.find("src=\"frames/key_panel_plastic_strain.png\""), std::string::npos);
  EXPECT_NE(html_.find("src=\"plots/wall_displacement.png\""), std::string::npos);
  EXPECT_NE(html_.find("href=\"particles.pvd\""), std::string::npos);
  EXPECT_NE(html_.find("<video controls preload=\"metadata\" src=\"animation.webm\" "
                       "poster=\"frames/key_panel.png\">"),
            std::string::npos);
  for (const auto& e : summary_[keys::kEffects]) {
    const std::string name = e[keys::effect::kName].get<std::string>();
    EXPECT_NE(html_.find("<code>" + name + "</code>"), std::string::npos) << name;
  }
}

// The run writes a frame every 0.1 s to t = 0.5 s: 6 frames, 0.6 s of real time, slowed to the
// shortest movie (5 s) at lround(6 / 5) = 1 frame a second: 6 s. In headless Chromium the
// report's <video> must load (readyState 2, HAVE_CURRENT_DATA, or more), last 6 s within 10 %,
// and move on (a quarter of a second at least) once played.
TEST_F(CaseReport, ItsMoviePlaysInChromium) {
  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(folder_ / contract::kFramesFolder)) {
    frames += entry.path().filename().string().rfind("frame_", 0) == 0 ? 1 : 0;
  }
  ASSERT_EQ(frames, 6u);
  const auto movie = testing::play_movie_in_chromium(folder_ / contract::kReport,
                                                     folder_ / "movie-chromium-profile");
  if (!movie.ran && movie.failure.find("not installed") != std::string::npos) {
    GTEST_SKIP() << movie.failure;
  }
  ASSERT_TRUE(movie.ran) << movie.failure;
  std::printf("in Chromium: %s, readyState %d, duration %.3f s, currentTime %.3f -> %.3f s\n",
              movie.outcome.c_str(), movie.ready_state, movie.duration, movie.start_time,
              movie.later_time);
  EXPECT_EQ(movie.outcome, "played") << "media error " << movie.error_code;
  EXPECT_GE(movie.ready_state, 2);
  EXPECT_NEAR(movie.duration, 6.0, 0.6);
  EXPECT_GE(movie.later_time - movie.start_time, 0.25);
}

// Why the movie is WebM: the same report with its <video> given the Theora movie instead does
// not play in Chromium (it has dropped Theora: media error 4, MEDIA_ERR_SRC_NOT_SUPPORTED).
// This also shows the probe above can fail.
TEST_F(CaseReport, ATheoraMovieDoesNotPlayInChromium) {
  const auto theora = run_sphwall("render " + folder_.string() + " --size 320x180 --movie ogv");
  ASSERT_EQ(theora.exit_code, contract::kOk) << theora.output;
  ASSERT_TRUE(fs::exists(folder_ / contract::kTheoraAnimation));
  const auto movie = testing::play_movie_in_chromium(
      folder_ / contract::kReport, folder_ / "movie-chromium-profile", contract::kTheoraAnimation);
  if (!movie.ran && movie.failure.find("not installed") != std::string::npos) {
    GTEST_SKIP() << movie.failure;
  }
  ASSERT_TRUE(movie.ran) << movie.failure;
  std::printf("in Chromium: %s, media error %d, readyState %d\n", movie.outcome.c_str(),
              movie.error_code, movie.ready_state);
  EXPECT_NE(movie.outcome, "played");
  EXPECT_EQ(movie.outcome, "error");
  EXPECT_EQ(movie.error_code, 4);
}

TEST_F(CaseReport, MarksEachDesignCheckPassOrFailByItsMinimum) {
  ASSERT_TRUE(summary_[keys::kDesignChecks][keys::design::kSlidingPass].is_boolean());
  ASSERT_FALSE(summary_[keys::kDesignChecks][keys::design::kOverturningPass].get<bool>());
  const auto row = [&](const std::string& label) {
    const std::size_t at = html_.find(label);
    return at == std::string::npos ? std::string() : html_.substr(at, html_.find("</tr>", at) - at);
  };
  const bool slides = summary_[keys::kDesignChecks][keys::design::kSlidingPass].get<bool>();
  const std::string sliding = slides ? "pass" : "fail";
  EXPECT_NE(row("Sliding F_s").find("verdict " + sliding + "\">" + sliding), std::string::npos);
  EXPECT_NE(row("Overturning F_t").find("verdict fail\">fail"), std::string::npos);
  // This wall stands on a fixed boundary: the bearing row says why nothing is checked.
  const std::string bearing = row("Bearing resistance R&#x2F;V");  // the page escapes '/' 
  EXPECT_NE(bearing.find("not checked"), std::string::npos) << bearing;
  EXPECT_NE(bearing.find("fixed boundary"), std::string::npos) << bearing;
}

// A wall on sand (tests/scenes/wall_on_sand.toml): the report's design checks and its verdict
// table give the bearing factor of EN 1997-1 Annex D, R/V = 0.706 by the hand calculation of
// tests/checks/test_design_checks.cpp (BearingCheck), and mark it failed.
TEST(BearingReport, AWallOnSandShowsItsBearingFactorAndFails) {
  const auto folder = testing::scratch_dir("report/bearing_on_sand");
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "wall_on_sand.toml";
  const auto run = run_sphwall("run " + scene.string() + " -o " + folder.string() +
                               " --quiet --report --set time.end=0.05");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const std::string html = testing::read_text(folder / contract::kReport);
  const auto row = [&](const std::string& label) {
    const std::size_t at = html.find(label);
    return at == std::string::npos ? std::string() : html.substr(at, html.find("</tr>", at) - at);
  };
  // The page escapes '/' as &#x2F;; the design table gives four digits, the verdict three.
  const std::string check = row("Bearing resistance R&#x2F;V (EN 1997-1 Annex D)");
  EXPECT_NE(check.find(">0.7064<"), std::string::npos) << check;
  EXPECT_NE(check.find("verdict fail\">fail"), std::string::npos) << check;
  const std::string verdict = row("bearing resistance R&#x2F;V at ");
  EXPECT_NE(verdict.find(">0.706<"), std::string::npos) << verdict;
  EXPECT_NE(html.find("bearing R&#x2F;V under the at-rest thrust (K0)"), std::string::npos);
}

// The earth-pressure case: the trial wedge's K_a, which for this level sand behind a smooth
// vertical back is Rankine's tan²(45° − 30°/2) = 1/3, beside the simulated active thrust and
// its ratio to ½ K_a γ H², in one table whose every number is the summary's.
TEST_F(CaseReport, ShowsTheTrialWedgesKaBesideTheSimulatedActiveThrust) {
  namespace v = keys::validation;
  // K_a of the run's soil: φ = 30°, ψ = 0 under Bui's constants acts as sin φ' = √(3/13)
  // (docs/method.md §8a), so K_a = (1 − sin φ')/(1 + sin φ') = 0.351000.
  const double sin_phi = std::sqrt(3.0 / 13.0);
  EXPECT_NEAR(summary_[keys::kDesignChecks][keys::design::kKaTrialWedge].get<double>(),
              (1.0 - sin_phi) / (1.0 + sin_phi), 1e-6);
  ASSERT_TRUE(summary_[keys::kValidation][v::kActiveRatio].is_number());
  const std::size_t at = html_.find("The trial wedge against the simulated active thrust");
  ASSERT_NE(at, std::string::npos);
  const std::size_t table = html_.find("<table", at);
  const auto cells =
      testing::report_cells(html_.substr(table, html_.find("</table>", table) - table));
  std::set<std::string> shown;
  for (const auto& c : cells) shown.insert(c.key);
  for (const std::string key : {keys::path(keys::kDesignChecks, keys::design::kKaTrialWedge),
                                keys::path(keys::kValidation, v::kKaRankine),
                                keys::path(keys::kValidation, v::kActiveThrust),
                                keys::path(keys::kValidation, v::kActiveRatio)}) {
    EXPECT_TRUE(shown.count(key)) << key;
  }
  EXPECT_EQ(cells.front().text, "0.351");  // the trial wedge's K_a, first (four digits)
}

// The report states the strength the run's soil has beside the scene's (docs/method.md §8a):
// φ' = asin √(3/13) = 28.71° against the scene's 30°.
TEST_F(CaseReport, StatesTheStrengthTheRunsSoilHas) {
  const std::size_t at = html_.find("in the run: φ = 28.71°, c = 0 kPa");
  ASSERT_NE(at, std::string::npos) << "no strength sentence";
  EXPECT_NE(html_.find("where the scene gives φ = 30°", at), std::string::npos);
  EXPECT_NE(html_.find("soil strength used (the run&#39;s soil)"), std::string::npos);
}

TEST_F(CaseReport, ListsValuesThatDifferFromDefaultsFirst) {
  const std::size_t changed_table = html_.find("<table class=\"parameters\">");
  const std::size_t full_table = html_.find("<details>");
  ASSERT_NE(changed_table, std::string::npos);
  const std::string changed = html_.substr(changed_table, full_table - changed_table);
  EXPECT_NE(changed.find("<code>sph.dx</code>"), std::string::npos);
  EXPECT_NE(changed.find("<code>design.overturning_minimum</code>"), std::string::npos);
  // At its default: only in the full list.
  EXPECT_EQ(changed.find("<code>boundary.beta_max</code>"), std::string::npos);
  EXPECT_NE(html_.find("<code>boundary.beta_max</code>", full_table), std::string::npos);
}

TEST_F(CaseReport, EveryImageAndLinkResolvesInsideTheFolder) {
  const auto refs = testing::relative_references(html_);
  EXPECT_GE(refs.size(), 10u);
  for (const auto& r : refs) {
    EXPECT_TRUE(fs::exists(folder_ / r)) << r;
    EXPECT_EQ(r.find(".."), std::string::npos) << "leaves the folder: " << r;
  }
  EXPECT_TRUE(fs::exists(folder_ / contract::kStylesheet));
}

TEST_F(CaseReport, OpensInHeadlessChromiumWithoutErrors) {
  const fs::path shot = fs::path(SPHWALL_TEST_OUTPUT_DIR) / "screenshots" / "case_report.png";
  const auto browser = testing::load_in_chromium(folder_ / contract::kReport, shot);
  testing::expect_clean_load(browser, folder_);
  EXPECT_GE(browser.images, 6);  // the key panel and the plots
  EXPECT_GT(fs::file_size(shot), 50'000u) << "screenshot: " << shot;
  std::cout << "screenshot: " << shot.string() << "\n";
}

// A scene without soil (a block on the ground): the run renders its figures and writes its
// report, every number of which is the run's, with no row for a soil pair there is none of.
TEST(CaseReportWithoutSoil, IsWrittenWithTheRunsNumbers) {
  const fs::path folder = testing::scratch_dir("report/wall_only");
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "wall_only.toml";
  const auto run =
      run_sphwall("run " + scene.string() + " -o " + folder.string() + " --quiet --report");
  ASSERT_EQ(run.exit_code, contract::kOk) << run.output;
  const std::string html = testing::read_text(folder / contract::kReport);
  int numbers = 0, values = 0;
  for (const auto& p :
       testing::mismatched_cells(folder, testing::report_cells(html), numbers, values)) {
    ADD_FAILURE() << p;
  }
  EXPECT_GE(numbers, 20);
  EXPECT_EQ(html.find("closest soil pair"), std::string::npos);
  EXPECT_NE(html.find("src=\"plots/wall_displacement.png\""), std::string::npos);
  for (const auto& r : testing::relative_references(html)) {
    EXPECT_TRUE(fs::exists(folder / r)) << r;
  }
}

TEST(ReportCommand, RefusesAFolderThatIsNeitherARunNorASweep) {
  const fs::path empty = testing::scratch_dir("report/empty");
  fs::create_directories(empty);
  const auto result = run_sphwall("report " + empty.string());
  EXPECT_EQ(result.exit_code, contract::kBadInput);
  EXPECT_NE(result.output.find("holds neither a run (summary.json), a sweep"), std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(empty / contract::kReport));
}

}  // namespace
}  // namespace sphwall
