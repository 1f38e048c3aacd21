// A named column of the run's time series, with its unit.
#pragma once

#include <string>

namespace sphwall {

struct SeriesColumn {
  std::string name;
  std::string unit;
};

}  // namespace sphwall
