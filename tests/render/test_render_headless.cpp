// `sphwall render` with no display at all (DISPLAY unset): every frame is written, through a
// temporary name that does not stay behind, and shows more than the background.
#include <gtest/gtest.h>

#include "contract/run_folder.hpp"
#include "render_test_support.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;

TEST(RenderHeadless, WritesNonBlankFramesWithoutDisplay) {
  const fs::path run = testing::copy_of_fixture("wall_run", "render_headless");
  const auto result =
      testing::run_sphwall_without_display("render " + run.string() + " --size 320x180");
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  EXPECT_NE(result.output.find("frame 2 of 2"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("GLEW could not be initialized"), std::string::npos)
      << result.output;

  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(run / contract::kFramesFolder)) {
    const fs::path png = entry.path();
    if (png.filename() == contract::kFramesSidecar) continue;
    ASSERT_EQ(png.extension(), ".png") << "left behind: " << png;
    if (!png.filename().string().starts_with("frame_")) continue;  // key frames and their panel
    const auto image = testing::read_png(png);
    ASSERT_TRUE(image) << png << " is not a PNG";
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], 320);
    EXPECT_EQ(dims[1], 180);
    // Soil, ground, wall and labels cover far more than 5 % of the image.
    EXPECT_GT(testing::share_unlike_background(image), 0.05) << png << " is blank";
    ++frames;
  }
  EXPECT_EQ(frames, 2u);
  EXPECT_TRUE(fs::exists(run / contract::kFramesFolder / contract::frame_image(0)));
  EXPECT_TRUE(fs::exists(run / contract::kFramesFolder / contract::frame_image(1)));
}

// A folder that is no run is bad input (exit code 2), as is a malformed size.
TEST(RenderHeadless, RefusesWhatIsNotARunFolder) {
  const fs::path empty = testing::scratch_dir("render_not_a_run");
  fs::create_directories(empty);
  const auto no_run = testing::run_sphwall_without_display("render " + empty.string());
  EXPECT_EQ(no_run.exit_code, contract::kBadInput) << no_run.output;
  EXPECT_NE(no_run.output.find(contract::kParticles), std::string::npos) << no_run.output;

  const fs::path run = testing::copy_of_fixture("wall_run", "render_bad_size");
  const auto bad_size =
      testing::run_sphwall_without_display("render " + run.string() + " --size 400by225");
  EXPECT_EQ(bad_size.exit_code, contract::kBadInput) << bad_size.output;
  EXPECT_FALSE(fs::exists(run / contract::kFramesFolder));
}

}  // namespace
}  // namespace sphwall
