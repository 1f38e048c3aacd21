// The fixture run's frames, rendered at a fixed small size, against committed baseline images,
// compared with vtkImageDifference as VTK's own regression tests compare theirs.
//
// After an intended change of the figures: SPHWALL_REGENERATE_BASELINES=1 ctest -L render
// rewrites the baselines from the images rendered (look at them before committing).
#include <gtest/gtest.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkPNGWriter.h>

#include <cstdlib>
#include <string>

#include "render_test_support.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;
using testing::read_png;
using testing::run_sphwall;

// vtkImageDifference's thresholded error: the sum over the pixels of each one's difference
// beyond VTK's per-channel tolerance (with 3x3 averaging and one-pixel shifts allowed), 0 for
// images that agree. The bound is that of VTK's own image tests: any pixel clearly off fails,
// while antialiasing noise passes. (Drawing the wall grey instead of near-black gives ~400.)
constexpr double kLargestError = 0.05;
constexpr const char* kRegenerateVariable = "SPHWALL_REGENERATE_BASELINES";

bool regenerating_baselines() {
  const char* value = std::getenv(kRegenerateVariable);
  return value && std::string(value) == "1";
}

// vtkImageDifference compares RGB only.
vtkSmartPointer<vtkImageData> rgb(vtkImageData* image) {
  if (image->GetNumberOfScalarComponents() == 3) return image;
  vtkNew<vtkImageExtractComponents> extract;
  extract->SetInputData(image);
  extract->SetComponents(0, 1, 2);
  extract->Update();
  return extract->GetOutput();
}

struct Comparison {
  double error;  // thresholded error
  bool same_size;
};

// Compares and writes the difference image to `diff_png`.
Comparison compare_images(const fs::path& rendered, const fs::path& baseline,
                          const fs::path& diff_png) {
  auto image = read_png(rendered);
  auto reference = read_png(baseline);
  int a[3], b[3];
  image->GetDimensions(a);
  reference->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1]) return {1.0, false};

  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(rgb(image));
  difference->SetImageData(rgb(reference));
  difference->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(diff_png.c_str());
  writer->SetInputConnection(difference->GetOutputPort());
  writer->Write();
  return {difference->GetThresholdedError(), true};
}

TEST(RenderBaseline, FramesMatchTheCommittedImages) {
  const fs::path run = testing::copy_of_fixture("wall_run", "render_baseline");
  const auto result = run_sphwall("render " + run.string() + " --size 400x225");
  ASSERT_EQ(result.exit_code, 0) << result.output;

  for (const std::string name : {"frame_000000.png", "frame_000001.png"}) {
    const fs::path rendered = run / "frames" / name;
    const fs::path baseline = testing::render_baselines() / name;
    ASSERT_TRUE(fs::exists(rendered)) << result.output;
    if (regenerating_baselines()) {
      fs::copy_file(rendered, baseline, fs::copy_options::overwrite_existing);
      continue;
    }
    ASSERT_TRUE(fs::exists(baseline))
        << "no baseline " << baseline << "; make it with " << kRegenerateVariable << "=1";
    const fs::path diff = run / ("diff_" + name);
    const Comparison c = compare_images(rendered, baseline, diff);
    ASSERT_TRUE(c.same_size) << rendered << " and " << baseline << " differ in size";
    EXPECT_LE(c.error, kLargestError)
        << rendered << " differs from " << baseline << " (thresholded error " << c.error
        << "); difference image: " << diff;
  }
  if (regenerating_baselines()) {
    GTEST_SKIP() << "baselines rewritten in " << testing::render_baselines();
  }
}

}  // namespace
}  // namespace sphwall
