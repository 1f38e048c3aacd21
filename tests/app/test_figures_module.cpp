// The renderer is a module loaded only when a command draws (report/figures.hpp,
// report/figures_module.hpp): the executable alone runs a scene, and a command that draws
// without the module beside it says which file it could not load (exit code 1, internal: the
// build is incomplete, not the input).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "contract/run_folder.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;

TEST(FiguresModule, TheCommandRunsWithoutTheRendererAndNamesItWhenItDraws) {
  const fs::path folder = testing::scratch_dir("figures_module/alone");
  fs::create_directories(folder);
  const fs::path alone = folder / "sphwall";
  fs::copy_file(SPHWALL_EXECUTABLE, alone);
  ASSERT_FALSE(fs::exists(folder / "libsphwall_figures.so"));
  const fs::path scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const fs::path out = folder / "run";
  const auto ran =
      testing::run_executable(alone, "run " + scene.string() + " -o " + out.string() + " --quiet");
  ASSERT_EQ(ran.exit_code, contract::kOk) << ran.output;
  EXPECT_TRUE(fs::exists(out / contract::kSummary));
  const auto drawn = testing::run_executable(alone, "render " + out.string());
  EXPECT_EQ(drawn.exit_code, contract::kInternalError) << drawn.output;
  EXPECT_NE(drawn.output.find("cannot load the renderer module " +
                              (folder / "libsphwall_figures.so").string()),
            std::string::npos)
      << drawn.output;
  EXPECT_FALSE(fs::exists(out / contract::kFramesFolder / contract::kKeyPanel));
  // With the module beside it (the build's executable), the same folder is drawn.
  const auto built = testing::run_sphwall("render " + out.string());
  EXPECT_EQ(built.exit_code, contract::kOk) << built.output;
  EXPECT_TRUE(fs::exists(out / contract::kFramesFolder / contract::kKeyPanel));
}

}  // namespace
}  // namespace sphwall
