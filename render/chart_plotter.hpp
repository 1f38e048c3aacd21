// Line charts (vtkChartXY) drawn without a display and saved as PNG, one after another on the
// same offscreen canvas.
#pragma once

#include <vtkContextView.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <vector>

#include "render/image_size.hpp"
#include "render/offscreen_canvas.hpp"

namespace sphwall::render {

// One more line on a chart, with its legend label.
struct ChartLine {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
};

struct LineChart {
  std::string title;
  std::string x_title;  // axis titles carry the units: "t [s]"
  std::string y_title;
  std::vector<double> x;
  std::vector<double> y;
  std::string label = "simulated";  // of the line x, y in the legend
  bool point_markers = false;       // mark each point of the line (few points: a sweep)
  // Further lines drawn over the first in other colours (a sweep's variants).
  std::vector<ChartLine> more_lines;
  // Reference values (e.g. a published result) drawn as markers beside the line.
  std::vector<std::pair<double, double>> reference;
  std::string reference_label;
  // Both axes logarithmic (values must be positive), ticks left to VTK.
  bool log_axes = false;
};

class ChartPlotter {
 public:
  explicit ChartPlotter(ImageSize size);

  // Draws `chart` and writes it to `png` atomically.
  void plot(const LineChart& chart, const std::filesystem::path& png);

 private:
  int font_size_;
  OffscreenCanvas canvas_;
  vtkSmartPointer<vtkContextView> view_;
};

}  // namespace sphwall::render
