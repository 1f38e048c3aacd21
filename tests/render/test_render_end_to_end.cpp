// From scene to figure: a tiny solver run (tests/scenes/tiny_block.toml, 0.01 s) made by the
// sphwall executable, rendered small, and its last key frame compared by `sphwall compare`
// with the committed baseline in baselines/tiny_block/. SPHWALL_REGENERATE_BASELINES=1
// rewrites the baseline instead.
#include <gtest/gtest.h>

#include "contract/run_folder.hpp"
#include "render_test_support.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;

TEST(RenderEndToEnd, TinyRunKeyFrameMatchesTheBaseline) {
  const fs::path run = testing::scratch_dir("render_end_to_end");
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const auto solved = testing::run_sphwall("run " + scene.string() + " -o " + run.string() +
                                           " --set time.end=0.01 --quiet");
  ASSERT_EQ(solved.exit_code, contract::kOk) << solved.output;
  const auto rendered = testing::run_sphwall("render " + run.string() + " --size 320x180");
  ASSERT_EQ(rendered.exit_code, contract::kOk) << rendered.output;

  const fs::path baseline = testing::render_baselines() / "tiny_block";
  const std::string key_d = contract::key_frame_image('d');
  if (testing::regenerating_baselines()) {
    fs::create_directories(baseline);
    fs::copy_file(run / contract::kFramesFolder / key_d, baseline / key_d,
                  fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "baseline rewritten: " << baseline / key_d;
  }
  ASSERT_TRUE(fs::exists(baseline / key_d))
      << "no baseline in " << baseline << "; make it with " << testing::kRegenerateVariable << "=1";
  const auto compared = testing::run_sphwall("compare " + run.string() + " " + baseline.string());
  EXPECT_EQ(compared.exit_code, contract::kOk)
      << compared.output
      << "difference image: " << run / contract::kCompareFolder / ("diff_" + key_d);
}

// `sphwall run --report` renders the figures as soon as the run ends.
TEST(RenderEndToEnd, RunWithReportRendersItsFigures) {
  const fs::path run = testing::scratch_dir("render_run_report");
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const auto result = testing::run_sphwall("run " + scene.string() + " -o " + run.string() +
                                           " --set time.end=0.01 --quiet --report");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  EXPECT_TRUE(fs::exists(run / contract::kFramesFolder / contract::kKeyPanel)) << result.output;
  EXPECT_TRUE(fs::exists(run / contract::kPlotsFolder / "kinetic_energy.png")) << result.output;
  EXPECT_TRUE(fs::exists(run / contract::kAnimation)) << result.output;
}

}  // namespace
}  // namespace sphwall
