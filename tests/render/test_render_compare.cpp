// `sphwall compare OUT BASELINE_DIR`: a rendered run agrees with itself (exit 0), differs from
// a baseline of other images (exit 4) and leaves difference images either way; a missing
// folder or image is bad input (exit 2) and named.
#include <gtest/gtest.h>
#include <vtkPNGWriter.h>

#include "contract/run_folder.hpp"
#include "render_test_support.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;

// The fixture rendered small into a scratch folder `name`.
fs::path rendered_fixture(const std::string& name) {
  const fs::path run = testing::copy_of_fixture("wall_run", name);
  const auto result = testing::run_sphwall("render " + run.string() + " --size 320x180");
  EXPECT_EQ(result.exit_code, contract::kOk) << result.output;
  return run;
}

TEST(RenderCompare, AgreesWithItself) {
  const fs::path run = rendered_fixture("render_compare_same");
  const auto result = testing::run_sphwall("compare " + run.string() + " " +
                                           (run / contract::kFramesFolder).string());
  EXPECT_EQ(result.exit_code, contract::kOk) << result.output;
  EXPECT_NE(result.output.find("key_a.png  error 0  ok"), std::string::npos) << result.output;
  for (const std::string name : {contract::key_frame_image('a'), contract::key_frame_image('d'),
                                 std::string(contract::kKeyPanel)}) {
    EXPECT_TRUE(fs::exists(run / contract::kCompareFolder / ("diff_" + name))) << name;
  }
}

TEST(RenderCompare, FailsAgainstADifferentBaseline) {
  const fs::path run = rendered_fixture("render_compare_different");
  // The last frame (soil in motion, another time label) standing in for the first.
  const fs::path baseline = testing::scratch_dir("render_compare_different_baseline");
  fs::create_directories(baseline);
  fs::copy_file(run / contract::kFramesFolder / contract::key_frame_image('d'),
                baseline / contract::key_frame_image('a'));
  const auto result = testing::run_sphwall("compare " + run.string() + " " + baseline.string());
  EXPECT_EQ(result.exit_code, contract::kImagesDiffer) << result.output;
  EXPECT_NE(result.output.find("key_a.png  error"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("DIFFERS"), std::string::npos) << result.output;
  const auto diff = testing::read_png(run / contract::kCompareFolder /
                                      ("diff_" + contract::key_frame_image('a')));
  ASSERT_TRUE(diff) << result.output;
  EXPECT_GT(testing::share_unlike_background(diff), 0.0);

  // The threshold decides: under a huge one the same images pass.
  const auto loose = testing::run_sphwall("compare " + run.string() + " " + baseline.string() +
                                          " --threshold 1e9");
  EXPECT_EQ(loose.exit_code, contract::kOk) << loose.output;
}

// The same frame with one region changed, a 40 × 40 px square painted red over the scene as a
// wrong field value or a missing wall would change it, is beyond the threshold.
TEST(RenderCompare, FailsOnAFrameWithAChangedRegion) {
  const fs::path run = rendered_fixture("render_compare_region");
  const fs::path baseline = testing::scratch_dir("render_compare_region_baseline");
  fs::create_directories(baseline);
  const std::string key_d = contract::key_frame_image('d');
  const auto image = testing::read_png(run / contract::kFramesFolder / key_d);
  ASSERT_TRUE(image);
  const int components = image->GetNumberOfScalarComponents();
  for (int j = 70; j < 110; ++j) {
    for (int i = 120; i < 160; ++i) {
      auto* p = static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0));
      p[0] = 220, p[1] = 30, p[2] = 30;
      if (components == 4) p[3] = 255;
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((baseline / key_d).c_str());
  writer->Write();
  const auto result = testing::run_sphwall("compare " + run.string() + " " + baseline.string());
  EXPECT_EQ(result.exit_code, contract::kImagesDiffer) << result.output;
  EXPECT_NE(result.output.find("key_d.png  error"), std::string::npos) << result.output;
}

TEST(RenderCompare, ImagesOfAnotherSizeDiffer) {
  const fs::path run = rendered_fixture("render_compare_size");
  const fs::path baseline = testing::scratch_dir("render_compare_size_baseline");
  fs::create_directories(baseline);
  fs::copy_file(run / contract::kFramesFolder / contract::kKeyPanel,
                baseline / contract::key_frame_image('a'));
  const auto result = testing::run_sphwall("compare " + run.string() + " " + baseline.string());
  EXPECT_EQ(result.exit_code, contract::kImagesDiffer) << result.output;
  EXPECT_NE(result.output.find("key_a.png  size 320x180, baseline"), std::string::npos)
      << result.output;
}

TEST(RenderCompare, NamesWhatIsMissing) {
  const fs::path run = rendered_fixture("render_compare_missing");
  const fs::path nowhere = testing::scratch_dir("render_compare_nowhere");
  const auto no_folder = testing::run_sphwall("compare " + run.string() + " " + nowhere.string());
  EXPECT_EQ(no_folder.exit_code, contract::kBadInput) << no_folder.output;
  EXPECT_NE(no_folder.output.find(nowhere.string()), std::string::npos) << no_folder.output;

  const fs::path baseline = testing::scratch_dir("render_compare_extra_baseline");
  fs::create_directories(baseline);
  fs::copy_file(run / contract::kFramesFolder / contract::key_frame_image('a'),
                baseline / contract::key_frame_image('e'));
  const auto no_image = testing::run_sphwall("compare " + run.string() + " " + baseline.string());
  EXPECT_EQ(no_image.exit_code, contract::kBadInput) << no_image.output;
  const std::string missing =
      (run / contract::kFramesFolder / contract::key_frame_image('e')).string();
  EXPECT_NE(no_image.output.find(missing), std::string::npos) << no_image.output;
  EXPECT_FALSE(fs::exists(run / contract::kCompareFolder));  // checked before anything is written

  const fs::path empty = testing::scratch_dir("render_compare_empty_baseline");
  fs::create_directories(empty);
  const auto no_keys = testing::run_sphwall("compare " + run.string() + " " + empty.string());
  EXPECT_EQ(no_keys.exit_code, contract::kBadInput) << no_keys.output;
  EXPECT_NE(no_keys.output.find("key_*.png"), std::string::npos) << no_keys.output;
}

}  // namespace
}  // namespace sphwall
