// What the renderer's tests share: a fresh copy of the fixture run to render into, PNG images
// read back for checks, and the switch that rewrites baseline images.
#pragma once

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "run_command.hpp"

namespace sphwall::testing {

inline std::filesystem::path render_fixture(const std::string& name) {
  return std::filesystem::path(SPHWALL_RENDER_FIXTURES) / name;
}

inline std::filesystem::path render_baselines() { return SPHWALL_RENDER_BASELINES; }

// After an intended change of the figures, SPHWALL_REGENERATE_BASELINES=1 makes the baseline
// tests rewrite their baselines from the images rendered instead of comparing.
inline constexpr const char* kRegenerateVariable = "SPHWALL_REGENERATE_BASELINES";

inline bool regenerating_baselines() {
  const char* value = std::getenv(kRegenerateVariable);
  return value && std::string(value) == "1";
}

// A copy of fixtures/`fixture` in a fresh scratch folder `name`: rendering writes into the run
// folder, and the committed fixture stays untouched.
inline std::filesystem::path copy_of_fixture(const std::string& fixture, const std::string& name) {
  const auto run = scratch_dir(name);
  std::filesystem::copy(render_fixture(fixture), run, std::filesystem::copy_options::recursive);
  return run;
}

// `sphwall ARGUMENTS` with DISPLAY removed from its environment, as on a machine without X.
inline CommandResult run_sphwall_without_display(const std::string& arguments) {
  return run_sphwall(arguments, "env -u DISPLAY ");
}

// The image of `png`; nullptr when it cannot be read.
inline vtkSmartPointer<vtkImageData> read_png(const std::filesystem::path& png) {
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(png.c_str())) return nullptr;
  reader->SetFileName(png.c_str());
  reader->Update();
  return reader->GetOutput();
}

// The share of pixels whose colour differs from the top-left corner's (the background).
inline double share_unlike_background(vtkImageData* image) {
  int dims[3];
  image->GetDimensions(dims);
  const int components = image->GetNumberOfScalarComponents();
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  const long count = static_cast<long>(dims[0]) * dims[1];
  const unsigned char* corner = pixels + (count - dims[0]) * components;  // rows bottom-up
  long unlike = 0;
  for (long p = 0; p < count; ++p) {
    for (int c = 0; c < components; ++c) {
      if (pixels[p * components + c] != corner[c]) {
        ++unlike;
        break;
      }
    }
  }
  return static_cast<double>(unlike) / static_cast<double>(count);
}

}  // namespace sphwall::testing
