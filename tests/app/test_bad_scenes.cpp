// Every file in tests/bad_scenes holds one scene mistake. Its first two lines say what the
// message must contain ("# expect: ...") and where it must point ("# at: line:column").
// Each must be refused with exit code 2, a file:line:column message, and no output folder.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "contract/run_folder.hpp"
#include "corpus_files.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace fs = std::filesystem;
using testing::run_sphwall;

std::vector<std::string> bad_scene_names() {
  return testing::corpus_names(testing::source_dir() / "tests" / "bad_scenes");
}

class BadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScene, RefusedWithLocationAndNothingWritten) {
  testing::expect_refused_as_its_header_says(
      "run", testing::source_dir() / "tests" / "bad_scenes" / (GetParam() + ".toml"),
      testing::scratch_dir("bad_scenes/" + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(bad_scene_names()));

TEST(BadScene, CorpusHasAtLeastThirtyMistakes) { EXPECT_GE(bad_scene_names().size(), 30u); }

// An output folder that cannot be created: exit 2 naming the folder and what to do, and the
// scene is not run.
TEST(BadOutput, UnwritableFolderIsRefused) {
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const fs::path out = "/proc/sphwall-cannot-write-here/out";
  const auto result = run_sphwall("run " + scene.string() + " -o " + out.string() + " --quiet");
  EXPECT_EQ(result.exit_code, contract::kBadInput) << result.output;
  EXPECT_NE(result.output.find(out.string() + ":1:1: error: cannot create or write the output "
                               "folder"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("choose a writable folder with -o"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

// A file where the output folder should be.
TEST(BadOutput, OutputPathIsAFile) {
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const fs::path out = testing::scratch_dir("output_is_file");
  std::ofstream(out) << "x";
  const auto result = run_sphwall("run " + scene.string() + " -o " + out.string() + " --quiet");
  EXPECT_EQ(result.exit_code, contract::kBadInput) << result.output;
  EXPECT_NE(result.output.find("the output path is a file"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::is_regular_file(out));
}

TEST(BadOverride, ValueOutOfRangeNamesTheSetArgument) {
  const fs::path scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const fs::path out = testing::scratch_dir("bad_override");
  const auto result = run_sphwall("run " + scene.string() + " -o " + out.string() +
                                  " --set time.cfl=1.5");
  EXPECT_EQ(result.exit_code, contract::kBadInput);
  EXPECT_NE(result.output.find("--set time.cfl=1.5:1:10: error: 'time.cfl' = 1.5 is outside"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadOverride, UnknownKey) {
  const fs::path scene = testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
  const auto result = run_sphwall("check " + scene.string() + " --set sph.spacing=0.01");
  EXPECT_EQ(result.exit_code, contract::kBadInput);
  EXPECT_NE(result.output.find("unknown key 'sph.spacing'"), std::string::npos) << result.output;
}

TEST(BadOutput, ExistingRunIsNotOverwrittenWithoutFlag) {
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const fs::path out = testing::scratch_dir("existing_run");
  ASSERT_EQ(run_sphwall("run " + scene.string() + " -o " + out.string() + " --quiet").exit_code,
            contract::kOk);
  const auto first = fs::last_write_time(out / contract::kSummary);
  const auto again = run_sphwall("run " + scene.string() + " -o " + out.string() + " --quiet");
  EXPECT_EQ(again.exit_code, contract::kBadInput);
  EXPECT_NE(again.output.find("already holds a run"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(out / contract::kSummary), first);
}

// An explicit damping rate far beyond what the step can integrate (ζ Δt ≫ 1) makes the velocities
// grow without bound: exit code 3, a message naming step, time, particle and quantity, and the
// frames and summary written so far are kept. The density and time-step bounds are lifted so
// that the values run all the way to non-finite (with them the density or the time-step check
// stops the run earlier, which of the two first depending on round-off).
TEST(NumericalFailure, ExitsThreeAndKeepsItsWork) {
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const fs::path out = testing::scratch_dir("numerical_failure");
  const auto result = run_sphwall("run " + scene.string() + " -o " + out.string() +
                                  " --quiet --set time.end=0.5 --set effects=[\\\"gravity\\\",\\\"velocity_damping\\\"]"
                                  " --set velocity_damping.coefficient=1e6 --set health.max_compression=1e300 --set health.max_expansion=1"
                                  " --set health.min_dt_fraction=0");
  EXPECT_EQ(result.exit_code, contract::kNumericalFailure) << result.output;
  EXPECT_NE(result.output.find("numerical failure at step "), std::string::npos) << result.output;
  EXPECT_NE(result.output.find(", particle "), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("non-finite"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("CFL 0.2 too large for E = 1e+06 Pa"), std::string::npos)
      << result.output;
  EXPECT_TRUE(fs::exists(out / contract::vtu_frame(0)));
  std::ifstream in(out / contract::kSummary);
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary[keys::kStatus], keys::status::kNumericalFailure);
}

}  // namespace
}  // namespace sphwall
