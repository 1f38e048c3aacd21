// The "Accuracy and cost" section: `sphwall report STUDY` writes a report for every run of a
// study, each showing the study's errors, costs and observed order, numbers from study.json.
#include <gtest/gtest.h>

#include "contract/run_folder.hpp"
#include "report/ensemble_section.hpp"
#include "report/uncertainty_section.hpp"
#include "studies/study_convergence.hpp"
#include "report_checks.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;
using testing::run_sphwall;

TEST(StudyReport, EveryRunShowsTheStudysAccuracyAndCost) {
  const fs::path scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const fs::path study = testing::scratch_dir("report/study");
  ASSERT_EQ(run_sphwall("study " + scene.string() + " --refine 0.1,0.05,0.025 -o " +
                        study.string() + " --quiet")
                .exit_code,
            contract::kOk);
  const auto result = run_sphwall("report " + study.string());
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  const fs::path finest = study / contract::kStudyRunsFolder / "baseline" / "dx_0.025";
  EXPECT_NE(result.output.find((finest / contract::kReport).string()), std::string::npos)
      << result.output;
  for (const char* dx : {"dx_0.1", "dx_0.05", "dx_0.025"}) {
    const fs::path run = study / contract::kStudyRunsFolder / "baseline" / dx;
    const std::string html = testing::read_text(run / contract::kReport);
    ASSERT_NE(html.find("<section id=\"accuracy\">"), std::string::npos) << dx;
    std::size_t marks = 0;
    for (auto at = html.find("(this run)"); at != std::string::npos;
         at = html.find("(this run)", at + 1))
      ++marks;
    EXPECT_EQ(marks, 1u) << dx;
    EXPECT_NE(html.find("Observed order of convergence: "), std::string::npos) << dx;
    int numbers = 0, values = 0;
    for (const auto& p : testing::misplaced_cells(html)) ADD_FAILURE() << p;
    for (const auto& p :
         testing::mismatched_cells(run, testing::report_cells(html), numbers, values))
      ADD_FAILURE() << dx << ": " << p;
    EXPECT_GE(numbers, 3 * 8) << dx;  // eight figures of each of the three runs, and more
    for (const auto& r : testing::relative_references(html)) EXPECT_TRUE(fs::exists(run / r)) << r;
    EXPECT_NE(html.find("src=\"../../../plots/error_vs_cost.png\""), std::string::npos) << dx;
    // The discretisation uncertainty: its table, a sentence a quantity, and the figure of the
    // quantity against dx; no ensemble here, and the sentence says so.
    EXPECT_NE(html.find("<table class=\"numbers uncertainty\">"), std::string::npos) << dx;
    EXPECT_NE(html.find("src=\"../../../plots/quantity_vs_dx.png\""), std::string::npos) << dx;
    EXPECT_NE(html.find("from the discretisation over dx 100 mm to 25 mm"), std::string::npos)
        << dx;
    EXPECT_NE(html.find("The spread over seeds is not measured (no ensemble)."), std::string::npos)
        << dx;
    int uncertainty_numbers = 0;
    for (const auto& c : testing::report_cells(html)) {
      uncertainty_numbers += c.key.find(".discretisation_uncertainty.") != std::string::npos;
    }
    EXPECT_GE(uncertainty_numbers, 3 * 3) << dx;  // finest, U and the band of three quantities
  }
}

// A study with both a refinement and an ensemble of two seeds (a small backfill against a wall):
// every run's report shows the ensemble's table, each of its cells under its own header and each
// number equal to study.json's, and a sentence of each quantity's verdict.
TEST(StudyReport, EveryRunShowsTheEnsemblesSpread) {
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const fs::path study = testing::scratch_dir("report/study_ensemble");
  ASSERT_EQ(run_sphwall("study " + scene.string() + " --refine 0.2,0.15,0.1 --ensemble 2 -o " +
                        study.string() + " --quiet --set time.end=0.02")
                .exit_code,
            contract::kOk);
  const auto result = run_sphwall("report " + study.string());
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  const fs::path seed_1 = study / contract::kEnsembleFolder / contract::ensemble_seed_folder(1);
  const fs::path finest = study / contract::kStudyRunsFolder / "baseline" / "dx_0.1";
  const auto manifest = nlohmann::json::parse(testing::read_text(study / contract::kStudyManifest));
  for (const fs::path& run : {seed_1, study / contract::kEnsembleFolder / "seed_2", finest}) {
    const std::string html = testing::read_text(run / contract::kReport);
    ASSERT_NE(html.find("<h3 id=\"ensemble\">Ensemble: the spread over seeds</h3>"),
              std::string::npos)
        << run;
    ASSERT_NE(html.find("<table class=\"numbers ensemble\">"), std::string::npos) << run;
    for (const auto& p : testing::misplaced_cells(html)) ADD_FAILURE() << run << ": " << p;
    const auto cells = testing::report_cells(html);
    int numbers = 0, values = 0;
    for (const auto& p : testing::mismatched_cells(run, cells, numbers, values))
      ADD_FAILURE() << run << ": " << p;
    // Mean, std, min, max and spread of each of the wall's quantities (displacements and tilts):
    // the numbers of study.json's ensemble block, each checked above.
    int expected = 0;
    for (const auto& [name, s] : manifest["ensemble"]["statistics"].items()) {
      for (const char* key : {"mean", "std", "min", "max", "relative_spread"}) {
        expected += s[key].is_number();
      }
    }
    EXPECT_GE(expected, 10);  // the displacement and the tilt at least
    // Counted in the ensemble's own table: the uncertainty table cites the std beside U too.
    const auto table_start = html.find("<table class=\"numbers ensemble\">");
    const std::string ensemble_table =
        html.substr(table_start, html.find("</table>", table_start) - table_start);
    int ensemble_numbers = 0;
    for (const auto& c : testing::report_cells(ensemble_table)) {
      if (c.css_class == "num" && c.key.rfind("ensemble.statistics.", 0) == 0) {
        EXPECT_EQ(c.source, run == finest ? "../../../study.json" : "../../study.json") << run;
        ++ensemble_numbers;
      }
    }
    EXPECT_EQ(ensemble_numbers, expected) << run;
    EXPECT_NE(html.find("Wall displacement"), std::string::npos) << run;
    EXPECT_NE(html.find("over 2 seeds"), std::string::npos) << run;
    for (const auto& r : testing::relative_references(html)) EXPECT_TRUE(fs::exists(run / r)) << r;
  }
  EXPECT_NE(testing::read_text(seed_1 / contract::kReport).find("This run is seed 1."),
            std::string::npos);
  // The refinement's table is in the ensemble's reports too, with no run marked as this one.
  const std::string seed_html = testing::read_text(seed_1 / contract::kReport);
  EXPECT_NE(seed_html.find("The study holds a refinement study of 3 runs"), std::string::npos);
  EXPECT_EQ(seed_html.find("(this run)"), std::string::npos);
  // Both error bars side by side, the spread's with the dx and amplitude it was measured at, and
  // in the outcome's headline of the finest run.
  const std::string finest_html = testing::read_text(finest / contract::kReport);
  EXPECT_NE(finest_html.find("Over the ensemble (2 seeds at dx = 100 mm, each soil lattice moved "
                             "by up to 1e-09 dx) its standard deviation is "),
            std::string::npos);
  EXPECT_NE(finest_html.find("Its study: Wall displacement: "), std::string::npos);
}

// The sentence of a quantity, from its numbers: mean ± std when reproducible, the band when not
// (the wall's displacement in metres shown in mm).
TEST(EnsembleSentence, QuotesMeanAndStdOrTheBand) {
  const nlohmann::json reproducible = {{"count", 5},
                                       {"mean", 0.0123},
                                       {"std", 0.0004},
                                       {"min", 0.0118},
                                       {"max", 0.0129},
                                       {"relative_spread", 0.0323},
                                       {"verdict", "reproducible"}};
  EXPECT_EQ(report::ensemble_sentence("wall_final_displacement_x_m", reproducible),
            "Wall displacement 12.3 ± 0.4 mm over 5 seeds (3.2 %): reproducible.");
  const nlohmann::json chaotic = {
      {"count", 5},    {"mean", 0.0075},          {"std", 0.0021},       {"min", 0.0051},
      {"max", 0.0098}, {"relative_spread", 0.28}, {"verdict", "chaotic"}};
  EXPECT_EQ(report::ensemble_sentence("wall_final_displacement_x_m", chaotic),
            "Wall displacement over 5 seeds: chaotic (spread 28 %); the band is 5.1–9.8 mm, not "
            "one number.");
  // An onset two of five seeds show: said so, with where it happens.
  const nlohmann::json some = {{"count", 2},          {"mean", 3.0}, {"std", 0.0},
                               {"min", 3.0},          {"max", 3.0},  {"relative_spread", 0.0},
                               {"verdict", "chaotic"}};
  EXPECT_EQ(report::ensemble_sentence("onset_wall_tilting_g", some, 5),
            "Onset wall tilting g: in 2 of 5 seeds only: chaotic; where it happens, 3–3.");
  const nlohmann::json tilt = {{"count", 3},
                               {"mean", 1.5},
                               {"std", 0.01},
                               {"min", 1.49},
                               {"max", 1.51},
                               {"relative_spread", 0.01 / 1.5},
                               {"verdict", "reproducible"}};
  EXPECT_EQ(report::ensemble_sentence("wall_max_abs_tilt_deg", tilt),
            "Wall tilt 1.5 ± 0.01° over 3 seeds (0.67 %): reproducible.");
}

// The sentence of a monotone series says whether it is in the asymptotic range: with the
// default case's measured final displacements (docs/validation.md: 4.666 / 4.576 / 4.499 mm at
// dx 0.1 / 0.05 / 0.025 m, Celik's p = 0.225 and ratio 0.86) it converges slowly; with
// φ = 4 + 100 h², of order 2 exactly, it converges.
TEST(UncertaintySentence, AMonotoneSeriesBelowFirstOrderIsSaidToConvergeSlowly) {
  const auto study_of = [](const std::vector<double>& dx, const std::vector<double>& values) {
    const std::string q = "wall_final_displacement_x_m";
    return nlohmann::json{
        {"quantities", {q}},
        {"variants",
         {{{"name", "baseline"},
           {"convergence",
            {{q,
              {{"discretisation_uncertainty",
                to_json(discretisation_uncertainty(dx, values))}}}}}}}}};
  };
  const std::vector<double> dx = {0.1, 0.05, 0.025};
  const std::string slow = report::uncertainty_sentence(
      study_of(dx, {4.666e-3, 4.576e-3, 4.499e-3}), "wall_final_displacement_x_m", false);
  EXPECT_NE(slow.find("converges slowly: the finer halving moves it 0.86 times as much as the "
                      "coarser (observed order 0.225, below 1)"),
            std::string::npos)
      << slow;
  EXPECT_EQ(slow.find("converges monotonically"), std::string::npos) << slow;
  std::vector<double> second_order;
  for (double h : dx) second_order.push_back(4e-3 + 0.1 * h * h);
  const std::string fast = report::uncertainty_sentence(study_of(dx, second_order),
                                                        "wall_final_displacement_x_m", false);
  EXPECT_NE(fast.find("converges monotonically (observed order 2,"), std::string::npos) << fast;
}

}  // namespace
}  // namespace sphwall
