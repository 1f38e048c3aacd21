// A number for summary.json: the value, or null where there is none or it is not finite.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

namespace sphwall {

inline nlohmann::json finite_or_null(std::optional<double> v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace sphwall
