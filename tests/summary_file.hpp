// Reads the summary.json of a run folder, and runs a scene into one.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "contract/run_folder.hpp"
#include "run_command.hpp"

namespace sphwall::testing {

inline nlohmann::json read_summary(const std::filesystem::path& out);

// Runs `sphwall run SCENE -o OUT --quiet SETS` into the fresh folder `name` of the test output,
// expects exit 0 (with the command's output as the message) and returns its summary.json.
inline nlohmann::json run_to_summary(const std::filesystem::path& scene, const std::string& name,
                                     const std::string& sets = "") {
  const auto out = scratch_dir(name);
  const auto result =
      run_sphwall("run " + scene.string() + " -o " + out.string() + " --quiet " + sets);
  EXPECT_EQ(result.exit_code, contract::kOk) << result.output;
  return read_summary(out);
}

inline nlohmann::json read_summary(const std::filesystem::path& out) {
  std::ifstream in(out / contract::kSummary);
  return nlohmann::json::parse(in);
}

inline bool has_effect(const nlohmann::json& summary, const std::string& name) {
  namespace keys = contract::summary;
  for (const auto& e : summary[keys::kEffects]) {
    if (e[keys::effect::kName] == name) return true;
  }
  return false;
}

// Whether an effect or a term of a fused pass (a part of a name "a+b+c") is `name`.
inline bool has_term(const nlohmann::json& summary, const std::string& name) {
  namespace keys = contract::summary;
  for (const auto& e : summary[keys::kEffects]) {
    const std::string joined = "+" + e[keys::effect::kName].get<std::string>() + "+";
    if (joined.find("+" + name + "+") != std::string::npos) return true;
  }
  return false;
}

}  // namespace sphwall::testing
