// sphwall study on a coarse geostatic column: three resolutions, the σyy error against the
// analytical geostatic state falls as dx shrinks and its observed order is measured. The
// ensemble of seeds on a small backfill against a wall: its statistics recomputed from the
// seed runs' own summaries.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "contract/run_folder.hpp"
#include "run_command.hpp"
#include "studies/study_quantities.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
using testing::run_sphwall;

TEST(Study, GeostaticErrorFallsWithDxAndTheOrderIsMeasured) {
  const auto scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const auto out = testing::scratch_dir("study_geostatic");
  const auto result = run_sphwall("study " + scene.string() + " --refine 0.1,0.05,0.025 -o " +
                                  out.string() + " --quiet");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  std::ifstream in(out / contract::kStudyManifest);
  const auto study = nlohmann::json::parse(in);
  ASSERT_EQ(study["primary_quantity"], keys::validation::kSigmaYyL2RelativeError);
  const auto& baseline = study["variants"][0];
  ASSERT_EQ(baseline["runs"].size(), 3u);
  double previous = 1e300;
  for (const auto& run : baseline["runs"]) {
    ASSERT_EQ(run[keys::kStatus], keys::status::kCompleted);
    EXPECT_GT(run["particles"].get<int>(), 0);
    EXPECT_GT(run[keys::kWallSeconds].get<double>(), 0.0);
    const double error = run["qoi"][keys::validation::kSigmaYyL2RelativeError]["error"];
    EXPECT_LT(error, previous) << "dx = " << run["dx"];
    previous = error;
  }
  // Measured 1.7 (docs/validation.md); a first-order floor guards against a silent loss of convergence.
  const auto& fit = baseline["convergence"][keys::validation::kSigmaYyL2RelativeError];
  EXPECT_EQ(fit["method"], "exact");
  ASSERT_TRUE(fit["order"].is_number());
  EXPECT_GT(fit["order"].get<double>(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(out / contract::kStudyTable));
  for (const char* plot : {contract::kQuantityVsDxPlot, contract::kQuantityVsCostPlot,
                           contract::kErrorVsCostPlot}) {
    EXPECT_GT(std::filesystem::file_size(out / contract::kPlotsFolder / plot), 1000u) << plot;
  }
  // The discretisation uncertainty (Celik et al. 2008) of the same error, whose exact value is
  // 0: the GCI band about the finest run holds it, and the extrapolate is nearer it than the
  // finest run is (measured: p = 1.42, φ_ext = −0.0051 against 0.0091 at dx 0.025 m).
  namespace un = contract::study::uncertainty;
  const auto& u = fit[contract::study::fit::kUncertainty];
  ASSERT_EQ(u[un::kKind], "monotone") << u.dump(1);
  EXPECT_LE(u[un::kBandLow].get<double>(), 0.0);
  EXPECT_GE(u[un::kBandHigh].get<double>(), 0.0);
  EXPECT_LT(std::abs(u[un::kExtrapolatedValue].get<double>()), previous);
  // Every refinement run's summary carries the same block.
  const auto summary = testing::read_summary(out / baseline["runs"][2]["run_folder"].get<std::string>());
  EXPECT_EQ(summary[contract::study::kRunUncertainty][contract::study::kRunQuantities]
                   [keys::validation::kSigmaYyL2RelativeError],
            u);
  // What one more halving would cost: t = a dx^−k through the three wall times.
  const auto& next = fit[contract::study::fit::kNextHalving];
  EXPECT_DOUBLE_EQ(next[contract::study::next_halving::kSpacing].get<double>(), 0.0125);
  EXPECT_GT(next[contract::study::next_halving::kWallSeconds].get<double>(),
            baseline["runs"][2][keys::kWallSeconds].get<double>());
}

// Two spacings run, and the study says that an uncertainty needs three; one spacing, spacings
// that do not fall, and a varied Courant number outside the parameter table's (0, 1] are
// refused before anything runs (exit 2, naming the argument).
TEST(Study, TwoSpacingsRunAndSayAnUncertaintyNeedsThree) {
  const auto scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const auto out = testing::scratch_dir("study_two_spacings");
  const auto result = run_sphwall("study " + scene.string() + " --refine 0.1,0.05 -o " +
                                  out.string());
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  EXPECT_NE(result.output.find("it needs three resolutions, 2 ran"), std::string::npos)
      << result.output;
  std::ifstream in(out / contract::kStudyManifest);
  const auto study = nlohmann::json::parse(in);
  const auto& u = study["variants"][0]["convergence"][keys::validation::kSigmaYyL2RelativeError]
                       [contract::study::fit::kUncertainty];
  EXPECT_EQ(u[contract::study::uncertainty::kKind], "too_few");
  EXPECT_TRUE(u[contract::study::uncertainty::kUncertainty].is_null());
}

// With --vary cfl, the uncertainty over the time step at the finest dx: the scene's C = 0.2 and
// the varied 0.1, 0.4. A settled geostatic column is a fixed point of the step at any Δt, so
// its stress error barely moves with C (measured: U = 2.1e-7 on 0.033, observed order 1.00),
// far below its error over dx.
TEST(Study, ACourantSeriesGivesTheUncertaintyOverTheTimeStep) {
  const auto scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const auto out = testing::scratch_dir("study_courant");
  const auto result = run_sphwall("study " + scene.string() +
                                  " --refine 0.1,0.05 --vary cfl=0.1,0.4 --quiet -o " + out.string());
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  std::ifstream in(out / contract::kStudyManifest);
  const auto study = nlohmann::json::parse(in);
  namespace ts = contract::study::time_step;
  namespace un = contract::study::uncertainty;
  const auto& block = study[contract::study::kTimeStep];
  EXPECT_EQ(block[ts::kDx].get<double>(), 0.05);
  EXPECT_EQ(block[ts::kCourant], (std::vector<double>{0.1, 0.2, 0.4}));
  const auto& u = block[ts::kQuantities][keys::validation::kSigmaYyL2RelativeError]
                       [contract::study::fit::kUncertainty];
  ASSERT_TRUE(u[un::kUncertainty].is_number()) << u.dump(1);
  EXPECT_LT(u[un::kUncertainty].get<double>(), 1e-3 * u[un::kValues][0].get<double>());
  EXPECT_TRUE(block[contract::study::kCost].is_object());
}

TEST(Study, RefusesBadSpacingsAndACourantSeriesOutOfRange) {
  const auto scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const std::pair<const char*, const char*> cases[] = {
      {"--refine 0.1", "--refine"},
      {"--refine 0.1,0.05,0.05", "does not fall below"},
      {"--refine 0.05,0.1,0.025", "does not fall below"},
      {"--refine 0.1,0.05,0.025 --vary cfl=0.2,1.2", "--vary cfl=0.2,1.2"}};
  int k = 0;
  for (const auto& [arguments, named] : cases) {
    const auto out = testing::scratch_dir("study_bad_refine_" + std::to_string(k++));
    const auto result =
        run_sphwall("study " + scene.string() + " " + arguments + " -o " + out.string());
    EXPECT_EQ(result.exit_code, contract::kBadInput) << arguments;
    EXPECT_NE(result.output.find(named), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out / contract::kStudyManifest)) << arguments;
    EXPECT_FALSE(std::filesystem::exists(out / contract::kStudyRunsFolder)) << arguments;
  }
}

namespace ensemble = contract::study::ensemble;

nlohmann::json read_manifest(const std::filesystem::path& study) {
  std::ifstream in(study / contract::kStudyManifest);
  return nlohmann::json::parse(in);
}

// The ensemble block against statistics recomputed here, from each seed's summary.json through
// the study's own quantities (mean Σv/n; s² = Σ(v − mean)²/(n − 1)).
void expect_statistics_of_the_seed_runs(const std::filesystem::path& study,
                                        const nlohmann::json& block) {
  std::map<std::string, std::vector<double>> values;
  for (const auto& run : block[ensemble::kRuns]) {
    const auto summary =
        testing::read_summary(study / run[ensemble::run::kFolder].get<std::string>());
    ASSERT_EQ(summary[keys::kStatus], keys::status::kCompleted);
    for (const Quantity& q : study_quantities(summary)) values[q.name].push_back(q.value);
  }
  ASSERT_FALSE(values.empty());
  ASSERT_EQ(block[ensemble::kStatistics].size(), values.size());
  for (const auto& [name, v] : values) {
    const auto& s = block[ensemble::kStatistics][name];
    const double n = static_cast<double>(v.size());
    double mean = 0.0, squares = 0.0;
    for (double x : v) mean += x / n;
    for (double x : v) squares += (x - mean) * (x - mean);
    const double sd = std::sqrt(squares / (n - 1.0));
    const double scale = std::max(std::abs(mean), 1e-300);
    EXPECT_EQ(s[ensemble::statistics::kCount].get<std::size_t>(), v.size()) << name;
    EXPECT_NEAR(s[ensemble::statistics::kMean].get<double>(), mean, 1e-12 * scale) << name;
    EXPECT_NEAR(s[ensemble::statistics::kStd].get<double>(), sd, 1e-9 * std::max(sd, 1e-300))
        << name;
    EXPECT_EQ(s[ensemble::statistics::kMin].get<double>(), *std::min_element(v.begin(), v.end()));
    EXPECT_EQ(s[ensemble::statistics::kMax].get<double>(), *std::max_element(v.begin(), v.end()));
    if (mean != 0.0) {
      const double spread = sd / std::abs(mean);
      EXPECT_NEAR(s[ensemble::statistics::kRelativeSpread].get<double>(), spread, 1e-9 * spread);
      EXPECT_EQ(s[ensemble::statistics::kVerdict],
                spread < 0.10 ? ensemble::verdict::kReproducible : ensemble::verdict::kChaotic)
          << name;
    }
  }
}

TEST(StudyEnsemble, RunsOneFolderASeedAndItsStatisticsAreTheSeedRuns) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const auto out = testing::scratch_dir("study_ensemble");
  const auto result = run_sphwall("study " + scene.string() + " --ensemble 3 -o " + out.string() +
                                  " --quiet --set time.end=0.03");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  const auto study = read_manifest(out);
  ASSERT_TRUE(study.contains(contract::study::kEnsemble)) << study.dump(2);
  const auto& block = study[contract::study::kEnsemble];
  EXPECT_EQ(block[ensemble::kCount], 3);
  EXPECT_EQ(block[ensemble::kSeeds], nlohmann::json({1, 2, 3}));
  EXPECT_EQ(block[ensemble::kAmplitude].get<double>(), 1e-9);  // the default
  EXPECT_EQ(block[ensemble::kDx].get<double>(), 0.1);          // the scene's own
  EXPECT_TRUE(study["variants"].empty());                      // no --refine, no refinement
  ASSERT_EQ(block[ensemble::kRuns].size(), 3u);
  for (int seed = 1; seed <= 3; ++seed) {
    const auto folder = out / contract::kEnsembleFolder / contract::ensemble_seed_folder(seed);
    EXPECT_EQ(block[ensemble::kRuns][seed - 1][ensemble::run::kFolder],
              "ensemble/seed_" + std::to_string(seed));
    // Each run's resolved scene holds its seed and the amplitude.
    const auto resolved = toml::parse_file((folder / contract::kResolvedScene).string());
    EXPECT_EQ(resolved.at_path("sph.perturbation_seed").value<std::int64_t>(), seed);
    EXPECT_EQ(resolved.at_path("sph.position_perturbation").value<double>(), 1e-9);
  }
  // The two wall quantities of a run with a wall.
  EXPECT_TRUE(block[ensemble::kStatistics].contains("wall_final_displacement_x_m"));
  expect_statistics_of_the_seed_runs(out, block);
  EXPECT_NE(result.output.find("ensemble of 3 seeds"), std::string::npos) << result.output;
}

TEST(StudyEnsemble, WithARefinementRunsAtItsFinestSpacing) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const auto out = testing::scratch_dir("study_ensemble_refine");
  const auto result = run_sphwall("study " + scene.string() +
                                  " --refine 0.2,0.15,0.1 --ensemble "
                                  "2 --perturbation 1e-6 -o " +
                                  out.string() + " --quiet --set time.end=0.02");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  const auto study = read_manifest(out);
  ASSERT_EQ(study["variants"][0]["runs"].size(), 3u);
  const auto& block = study[contract::study::kEnsemble];
  EXPECT_EQ(block[ensemble::kDx].get<double>(), 0.1);
  EXPECT_EQ(block[ensemble::kAmplitude].get<double>(), 1e-6);
  const auto seed_2 = testing::read_summary(out / "ensemble" / "seed_2");
  EXPECT_EQ(seed_2[keys::kDx].get<double>(), 0.1);
  expect_statistics_of_the_seed_runs(out, block);
}

// --ensemble-dx puts the seeds at a spacing of their own (here the refinement's coarsest, where
// they cost least), and the ensemble block says so; the refinement is the same.
TEST(StudyEnsemble, AtEnsembleDxRunsThereBesideTheRefinement) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const auto out = testing::scratch_dir("study_ensemble_dx");
  const auto result = run_sphwall("study " + scene.string() +
                                  " --refine 0.2,0.15,0.1 --ensemble 2 --ensemble-dx 0.2 "
                                  "--perturbation 1e-3 -o " +
                                  out.string() + " --quiet --set time.end=0.02");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  const auto study = read_manifest(out);
  ASSERT_EQ(study["variants"][0]["runs"].size(), 3u);
  EXPECT_EQ(study["variants"][0]["runs"][2]["dx"].get<double>(), 0.1);  // the finest, as before
  const auto& block = study[contract::study::kEnsemble];
  EXPECT_EQ(block[ensemble::kDx].get<double>(), 0.2);
  EXPECT_EQ(block[ensemble::kAmplitude].get<double>(), 1e-3);
  for (const char* seed : {"seed_1", "seed_2"}) {
    EXPECT_EQ(testing::read_summary(out / "ensemble" / seed)[keys::kDx].get<double>(), 0.2)
        << seed;
  }
  expect_statistics_of_the_seed_runs(out, block);
  EXPECT_NE(result.output.find("ensemble of 2 seeds at dx = 0.2 m, perturbation 0.001 dx"),
            std::string::npos)
      << result.output;
}

TEST(StudyEnsemble, RefusesAnEnsembleDxWithoutAnEnsembleOrAtZero) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const auto out = testing::scratch_dir("study_bad_ensemble_dx");
  const auto alone = run_sphwall("study " + scene.string() +
                                 " --refine 0.2,0.15,0.1 --ensemble-dx 0.2 -o " + out.string());
  EXPECT_EQ(alone.exit_code, contract::kBadInput);
  EXPECT_NE(alone.output.find("--ensemble-dx sets the ensemble's spacing: give --ensemble N"),
            std::string::npos)
      << alone.output;
  const auto negative = run_sphwall("study " + scene.string() +
                                    " --ensemble 2 --ensemble-dx 0 -o " + out.string());
  EXPECT_EQ(negative.exit_code, contract::kBadInput);
  EXPECT_NE(negative.output.find("--ensemble-dx 0: give the ensemble's lattice spacing"),
            std::string::npos)
      << negative.output;
  EXPECT_FALSE(std::filesystem::exists(out / contract::kStudyManifest));
}

TEST(StudyEnsemble, RefusesFewerThanTwoRunsAndABadAmplitude) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const auto out = testing::scratch_dir("study_bad_ensemble");
  const auto one = run_sphwall("study " + scene.string() + " --ensemble 1 -o " + out.string());
  EXPECT_EQ(one.exit_code, contract::kBadInput);
  EXPECT_NE(one.output.find("--ensemble 1: give two runs or more"), std::string::npos)
      << one.output;
  const auto large = run_sphwall("study " + scene.string() +
                                 " --ensemble 2 --perturbation 0.2 -o " + out.string());
  EXPECT_EQ(large.exit_code, contract::kBadInput);
  EXPECT_NE(large.output.find("--perturbation 0.2"), std::string::npos) << large.output;
  const auto neither = run_sphwall("study " + scene.string() + " -o " + out.string());
  EXPECT_EQ(neither.exit_code, contract::kBadInput);
  EXPECT_NE(neither.output.find("--ensemble N"), std::string::npos) << neither.output;
  EXPECT_FALSE(std::filesystem::exists(out / contract::kStudyManifest));
  EXPECT_FALSE(std::filesystem::exists(out / contract::kEnsembleFolder));
}

// --jobs 2 runs the same runs as one job, side by side as `sphwall run` processes: every
// quantity of every run, the fits and the ensemble's statistics equal to the last bit (a run's
// results do not depend on its thread count or its process: docs/method.md §16), and each run's
// log in the study's logs/ folder.
TEST(StudyJobs, SideBySideTheStudyIsTheSameToTheLastBit) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const std::string args = " --refine 0.2,0.15,0.1 --ensemble 2 --quiet --set time.end=0.02";
  const auto one = testing::scratch_dir("study_jobs_1");
  const auto two = testing::scratch_dir("study_jobs_2");
  const auto here = run_sphwall("study " + scene.string() + args + " --threads 1 -o " +
                                one.string());
  ASSERT_EQ(here.exit_code, contract::kOk) << here.output;
  const auto apart = run_sphwall("study " + scene.string() + args + " --jobs 2 -o " +
                                 two.string());
  ASSERT_EQ(apart.exit_code, contract::kOk) << apart.output;
  const auto a = read_manifest(one), b = read_manifest(two);
  ASSERT_EQ(a["variants"].size(), 1u);
  ASSERT_EQ(b["variants"][0]["runs"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& ra = a["variants"][0]["runs"][k];
    const auto& rb = b["variants"][0]["runs"][k];
    EXPECT_EQ(ra["run_folder"], rb["run_folder"]);
    EXPECT_EQ(ra[keys::kSteps], rb[keys::kSteps]);
    EXPECT_EQ(ra["qoi"], rb["qoi"]) << ra["run_folder"];
  }
  // The results, without what was measured of the machine: the wall times that the cost law
  // and the next halving's cost come from, and each seed's.
  const auto results = [](nlohmann::json study) {
    for (auto& [name, fit] : study["variants"][0]["convergence"].items()) {
      fit.erase(contract::study::fit::kNextHalving);
    }
    study["variants"][0].erase(contract::study::kCost);
    for (auto& run : study[contract::study::kEnsemble][ensemble::kRuns]) {
      run.erase(ensemble::run::kWallSeconds);
    }
    return study;
  };
  const auto ra = results(a), rb = results(b);
  EXPECT_EQ(ra["variants"][0]["convergence"], rb["variants"][0]["convergence"]);
  EXPECT_EQ(ra[contract::study::kEnsemble], rb[contract::study::kEnsemble]);
  EXPECT_TRUE(std::filesystem::exists(two / contract::kLogsFolder / "ensemble" / "seed_2.log"));
  EXPECT_TRUE(std::filesystem::exists(two / contract::kLogsFolder / "runs" / "baseline" /
                                      "dx_0.1.log"));
}

// A bad value is refused before any run starts, as with one job.
TEST(StudyJobs, BadInputIsRefusedBeforeAnyRun) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  const auto out = testing::scratch_dir("study_jobs_bad");
  const auto result = run_sphwall("study " + scene.string() +
                                  " --ensemble 2 --jobs 2 --set time.cfl=7 -o " + out.string());
  EXPECT_EQ(result.exit_code, contract::kBadInput);
  EXPECT_NE(result.output.find("cfl"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out / contract::kEnsembleFolder));
  EXPECT_FALSE(std::filesystem::exists(out / contract::kStudyManifest));
}

}  // namespace
}  // namespace sphwall
