// From scene to figure: a tiny solver run (tests/scenes/tiny_block.toml, 0.01 s) made by the
// sphwall executable, rendered small, and its last key frame compared by `sphwall compare`
// with the committed baseline in baselines/tiny_block/. SPHWALL_REGENERATE_BASELINES=1
// rewrites the baseline instead.
#include <gtest/gtest.h>

#include "render_test_support.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;

TEST(RenderEndToEnd, TinyRunKeyFrameMatchesTheBaseline) {
  const fs::path run = testing::scratch_dir("render_end_to_end");
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const auto solved = testing::run_sphwall("run " + scene.string() + " -o " + run.string() +
                                           " --set time.end=0.01 --quiet");
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  const auto rendered = testing::run_sphwall("render " + run.string() + " --size 320x180");
  ASSERT_EQ(rendered.exit_code, 0) << rendered.output;

  const fs::path baseline = testing::render_baselines() / "tiny_block";
  if (testing::regenerating_baselines()) {
    fs::create_directories(baseline);
    fs::copy_file(run / "frames" / "key_d.png", baseline / "key_d.png",
                  fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "baseline rewritten: " << baseline / "key_d.png";
  }
  ASSERT_TRUE(fs::exists(baseline / "key_d.png"))
      << "no baseline in " << baseline << "; make it with " << testing::kRegenerateVariable << "=1";
  const auto compared = testing::run_sphwall("compare " + run.string() + " " + baseline.string());
  EXPECT_EQ(compared.exit_code, 0)
      << compared.output << "difference image: " << run / "compare" / "diff_key_d.png";
}

// `sphwall run --report` renders the figures as soon as the run ends.
TEST(RenderEndToEnd, RunWithReportRendersItsFigures) {
  const fs::path run = testing::scratch_dir("render_run_report");
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const auto result = testing::run_sphwall("run " + scene.string() + " -o " + run.string() +
                                           " --set time.end=0.01 --quiet --report");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(run / "frames" / "key_panel.png")) << result.output;
  EXPECT_TRUE(fs::exists(run / "plots" / "kinetic_energy.png")) << result.output;
  EXPECT_TRUE(fs::exists(run / "animation.ogv")) << result.output;
}

}  // namespace
}  // namespace sphwall
