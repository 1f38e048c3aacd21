// Reads the summary.json of a run folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace sphwall::testing {

inline nlohmann::json read_summary(const std::filesystem::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

inline bool has_effect(const nlohmann::json& summary, const std::string& name) {
  for (const auto& e : summary["effects"]) {
    if (e["name"] == name) return true;
  }
  return false;
}

}  // namespace sphwall::testing
