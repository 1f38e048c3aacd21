#include "render/colour_map.hpp"

#include <algorithm>

namespace sphwall::render {

namespace {
constexpr int kColours = 256;
// The part of Turbo used: its darkest tenth at either end would read as the wall.
constexpr double kTurboFrom = 0.10;
constexpr double kTurboTo = 0.92;

struct Rgb {
  double r, g, b;
};

// Mikhailov's degree-5 polynomial fit of Turbo, x in [0, 1] (Google AI blog, 2019).
Rgb turbo(double x) {
  auto poly = [x](double c0, double c1, double c2, double c3, double c4, double c5) {
    return std::clamp(c0 + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * c5)))), 0.0, 1.0);
  };
  return {poly(0.13572138, 4.61539260, -42.66032258, 132.13108234, -152.94239396, 59.28637943),
          poly(0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604),
          poly(0.10667330, 12.64194608, -60.58204836, 110.36276771, -89.90310912, 27.34824973)};
}
}  // namespace

vtkSmartPointer<vtkLookupTable> speed_colour_map(double top) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(kColours);
  table->SetRange(0.0, top);
  for (int i = 0; i < kColours; ++i) {
    const double fraction = static_cast<double>(i) / (kColours - 1);
    const Rgb c = turbo(kTurboFrom + fraction * (kTurboTo - kTurboFrom));
    table->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  return table;
}

}  // namespace sphwall::render
