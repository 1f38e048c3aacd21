// `sphwall sweep`: variants as run folders, a second run that skips finished variants, job
// lists for Slurm and GNU parallel, the sweep report, and bad sweep files refused.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "report/browser_check.hpp"
#include "contract/run_folder.hpp"
#include "corpus_files.hpp"
#include "report/report_checks.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace fs = std::filesystem;
using testing::run_sphwall;

// A sweep of two stiffnesses of the tiny block, written beside a copy of its scene.
fs::path write_sweep(const fs::path& dir, const std::string& values) {
  fs::create_directories(dir);
  fs::copy_file(testing::source_dir() / "tests" / "scenes" / "tiny_block.toml", dir / "block.toml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "stiffness.sweep.toml")
      << "title = \"Block stiffness\"\n"
         "base = \"block.toml\"\n"
         "[[vary]]\n"
         "key = \"materials.soil.youngs_modulus\"\n"
         "label = \"E\"\n"
         "values = " << values << "\n";
  return dir / "stiffness.sweep.toml";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Sweep, SecondRunSkipsFinishedVariantsAndRunsOnlyNewOnes) {
  const fs::path dir = testing::scratch_dir("sweep/rerun");
  const fs::path sweep = write_sweep(dir, "[1.0e6, 2.0e6]");
  const fs::path out = dir / "out";
  const auto first = run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --jobs 2 --threads 1");
  ASSERT_EQ(first.exit_code, contract::kOk) << first.output;
  EXPECT_EQ(count(first.output, "sweep: started "), 2u) << first.output;
  const fs::path a = out / "youngs_modulus_1000000.0";
  const fs::path b = out / "youngs_modulus_2000000.0";
  for (const auto& v : {a, b}) {
    const auto s = nlohmann::json::parse(testing::read_text(v / contract::kSummary));
    EXPECT_EQ(s[keys::kStatus], keys::status::kCompleted) << v;
    EXPECT_TRUE(fs::exists(v / contract::kReport)) << v;
    EXPECT_NE(testing::read_text(v / contract::kReport).find("href=\"../report.html\""),
              std::string::npos);
  }
  EXPECT_TRUE(fs::exists(out / contract::kReport));
  const std::string summary_a = testing::read_text(a / contract::kSummary);
  const auto written_a = fs::last_write_time(a / contract::kSummary);

  const auto second = run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --jobs 2 --threads 1");
  ASSERT_EQ(second.exit_code, contract::kOk) << second.output;
  EXPECT_EQ(count(second.output, "already finished, skipped"), 2u) << second.output;
  EXPECT_EQ(count(second.output, "sweep: started "), 0u) << second.output;
  EXPECT_EQ(testing::read_text(a / contract::kSummary), summary_a);
  EXPECT_EQ(fs::last_write_time(a / contract::kSummary), written_a);

  // A third value: only it runs; the report lists all three.
  write_sweep(dir, "[1.0e6, 2.0e6, 4.0e6]");
  const auto third = run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --threads 1");
  ASSERT_EQ(third.exit_code, contract::kOk) << third.output;
  EXPECT_EQ(count(third.output, "already finished, skipped"), 2u) << third.output;
  EXPECT_EQ(count(third.output, "sweep: started youngs_modulus_4000000.0"), 1u) << third.output;
  // Both the verdict table under the title and the table of all variants link each of them.
  const std::string html = testing::read_text(out / contract::kReport);
  const auto table = [&](const std::string& name) {
    const auto start = html.find("<table class=\"numbers " + name + "\">");
    return start == std::string::npos ? std::string()
                                      : html.substr(start, html.find("</table>", start) - start);
  };
  EXPECT_EQ(count(table("headline"), "/report.html\">youngs_modulus_"), 3u);
  EXPECT_EQ(count(table("variants"), "/report.html\">youngs_modulus_"), 3u);
}

TEST(Sweep, ProductOfSceneFilesAndAValueRunsEveryCombination) {
  const fs::path dir = testing::scratch_dir("sweep/product");
  write_sweep(dir, "[1.0e6]");
  fs::copy_file(dir / "block.toml", dir / "other_block.toml");
  std::ofstream(dir / "product.sweep.toml") << "base = \"block.toml\"\n"
                                               "[[vary]]\nkey = \"scene\"\n"
                                               "values = [\"block.toml\", \"other_block.toml\"]\n"
                                               "[[vary]]\nkey = \"time.end\"\n"
                                               "values = [0.005, 0.01]\n";
  const fs::path out = dir / "out";
  const auto result = run_sphwall("sweep " + (dir / "product.sweep.toml").string() + " -o " +
                                  out.string() + " --jobs 2 --threads 1");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  for (const char* name : {"block__end_0.005", "block__end_0.01", "other_block__end_0.005",
                           "other_block__end_0.01"}) {
    ASSERT_TRUE(fs::exists(out / name / contract::kSummary)) << name << "\n" << result.output;
    const auto s = nlohmann::json::parse(testing::read_text(out / name / contract::kSummary));
    const double end = std::string(name).ends_with("0.005") ? 0.005 : 0.01;
    EXPECT_NEAR(s[keys::kSimulatedTime].get<double>(), end, 1e-9) << name;
  }
  const auto manifest = nlohmann::json::parse(testing::read_text(out / contract::kSweepManifest));
  EXPECT_EQ(manifest["variants"].size(), 4u);
  EXPECT_EQ(manifest["variants"][1]["values"][0], "block.toml");
  EXPECT_EQ(manifest["variants"][1]["values"][1], 0.01);
}

TEST(Sweep, AVariantKilledPartWayIsResumedFromItsCheckpoint) {
  const fs::path dir = testing::scratch_dir("sweep/resume");
  const fs::path sweep = write_sweep(dir, "[1.0e6, 2.0e6]");
  const fs::path out = dir / "out";
  ASSERT_EQ(run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --threads 1").exit_code,
            contract::kOk);
  // As a run killed before it could write its summary: the checkpoint is all it left.
  const fs::path killed = out / "youngs_modulus_2000000.0";
  fs::remove(killed / contract::kSummary);
  ASSERT_TRUE(fs::exists(killed / contract::kCheckpoint));
  const auto again = run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --threads 1");
  ASSERT_EQ(again.exit_code, contract::kOk) << again.output;
  EXPECT_EQ(count(again.output, "already finished, skipped"), 1u) << again.output;
  EXPECT_EQ(count(again.output, "youngs_modulus_2000000.0 stopped part-way, resumed"), 1u)
      << again.output;
  const auto s = nlohmann::json::parse(testing::read_text(killed / contract::kSummary));
  EXPECT_EQ(s[keys::kStatus], keys::status::kCompleted);
  EXPECT_TRUE(s.contains("resumed_from")) << s.dump(2);
  EXPECT_TRUE(fs::exists(killed / contract::kReport));
}

TEST(Sweep, AChangedBaseSceneRunsAgain) {
  const fs::path dir = testing::scratch_dir("sweep/changed_base");
  const fs::path sweep = write_sweep(dir, "[1.0e6]");
  const fs::path out = dir / "out";
  ASSERT_EQ(run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --threads 1").exit_code,
            contract::kOk);
  std::ofstream(dir / "block.toml", std::ios::app) << "\n[artificial_viscosity]\nalpha = 0.2\n";
  const auto again = run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --threads 1");
  ASSERT_EQ(again.exit_code, contract::kOk) << again.output;
  EXPECT_EQ(count(again.output, "already finished"), 0u) << again.output;
  EXPECT_EQ(count(again.output, "sweep: started "), 1u) << again.output;
}

TEST(Sweep, ReportNumbersEqualTheVariantsFilesAndItOpensInChromium) {
  const fs::path dir = testing::scratch_dir("sweep/report");
  const fs::path sweep = write_sweep(dir, "[1.0e6, 3.0e6]");
  const fs::path out = dir / "out";
  ASSERT_EQ(
      run_sphwall("sweep " + sweep.string() + " -o " + out.string() + " --jobs 2 --threads 1").exit_code,
      contract::kOk);
  const std::string html = testing::read_text(out / contract::kReport);
  int numbers = 0, values = 0;
  for (const auto& p : testing::misplaced_cells(html)) ADD_FAILURE() << p;
  for (const auto& p : testing::mismatched_cells(out, testing::report_cells(html), numbers, values))
    ADD_FAILURE() << p;
  EXPECT_GE(numbers, 2 * 5);  // swept value, particles, steps, times per variant
  for (const auto& r : testing::relative_references(html)) EXPECT_TRUE(fs::exists(out / r)) << r;
  EXPECT_NE(html.find("src=\"plots/kinetic_energy_overlay.png\""), std::string::npos);

  const fs::path shot = fs::path(SPHWALL_TEST_OUTPUT_DIR) / "screenshots" / "sweep_report.png";
  const auto browser = testing::load_in_chromium(out / contract::kReport, shot);
  testing::expect_clean_load(browser, out);
  EXPECT_GE(browser.images, 1);
}

TEST(Sweep, EmitsSlurmArrayAndParallelJobListsWithoutRunning) {
  const fs::path dir = testing::scratch_dir("sweep/emit");
  const fs::path sweep = write_sweep(dir, "[1.0e6, 2.0e6, 3.0e6]");
  const auto parallel = run_sphwall("sweep " + sweep.string() + " -o " + (dir / "p").string() +
                                    " --emit parallel --threads 1");
  ASSERT_EQ(parallel.exit_code, contract::kOk) << parallel.output;
  const std::string jobs = testing::read_text(dir / "p" / contract::kJobList);
  EXPECT_EQ(count(jobs, "\n"), 3u) << jobs;
  EXPECT_EQ(count(jobs, " run "), 3u) << jobs;
  EXPECT_EQ(count(jobs, "--set materials.soil.youngs_modulus=2000000.0"), 1u) << jobs;
  EXPECT_FALSE(fs::exists(dir / "p" / "youngs_modulus_1000000.0")) << "--emit must not run";

  const auto slurm = run_sphwall("sweep " + sweep.string() + " -o " + (dir / "s").string() +
                                 " --emit slurm --threads 2");
  ASSERT_EQ(slurm.exit_code, contract::kOk) << slurm.output;
  const std::string script = testing::read_text(dir / "s" / contract::kSlurmScript);
  EXPECT_NE(script.find("#SBATCH --array=0-2"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=2"), std::string::npos) << script;
  EXPECT_NE(script.find("${commands[$SLURM_ARRAY_TASK_ID]}"), std::string::npos) << script;
  EXPECT_EQ(count(script, " run "), 3u) << script;
  // The job list's commands are runnable as they are: run the first one here.
  const std::string first_job = jobs.substr(0, jobs.find('\n'));
  ASSERT_EQ(std::system(("OMP_NUM_THREADS=1 " + first_job + " > /dev/null 2>&1").c_str()), 0);
  const auto after = run_sphwall("sweep " + sweep.string() + " -o " + (dir / "p").string() +
                                 " --emit parallel --threads 1");
  EXPECT_NE(after.output.find("2 of 3 variants to run"), std::string::npos) << after.output;
}

// tests/bad_sweeps: one mistake per file, with "# expect:" and "# at: line:column" headers.
std::vector<std::string> bad_sweep_names() {
  return testing::corpus_names(testing::source_dir() / "tests" / "bad_sweeps");
}

class BadSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(BadSweep, RefusedWithLocationAndNothingWritten) {
  testing::expect_refused_as_its_header_says(
      "sweep", testing::source_dir() / "tests" / "bad_sweeps" / (GetParam() + ".toml"),
      testing::scratch_dir("bad_sweeps/" + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadSweep, ::testing::ValuesIn(bad_sweep_names()));

}  // namespace
}  // namespace sphwall
