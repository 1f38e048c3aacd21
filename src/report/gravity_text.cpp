#include "report/gravity_text.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "report/number_cell.hpp"

namespace sphwall::report {

std::string gravity_text(const toml::table& root) {
  bool gravity_on = false;
  if (const auto* effects = root["effects"].as_array()) {
    for (const auto& e : *effects) gravity_on = gravity_on || e.value_or(std::string()) == "gravity";
  }
  if (!gravity_on) return "no gravity";
  std::vector<double> multiples;
  if (const auto* schedule = root["gravity"]["schedule"].as_array()) {
    for (const auto& pair : *schedule) {
      if (const auto* p = pair.as_array(); p && p->size() == 2) {
        multiples.push_back(p->get(1)->value_or(1.0));
      }
    }
  }
  if (multiples.empty()) return "gravity";
  const auto [low, high] = std::minmax_element(multiples.begin(), multiples.end());
  if (*high - *low < 1e-12) return fmt::format("gravity at {} g", format_significant(*low, 3));
  return fmt::format("gravity ramped from {} g to {} g", format_significant(multiples.front(), 3),
                     format_significant(multiples.back(), 3));
}

}  // namespace sphwall::report
