// The key reference (config/key_reference, `sphwall keys`): docs/scene-keys.md is the command's
// output exactly, and every key that a scene of cases/ writes is declared there.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "config/key_reference.hpp"
#include "model/catalogue.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The dotted keys of every value of `table` that is not itself a table.
void leaf_keys(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string dotted = prefix.empty() ? std::string(key.str())
                                              : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      leaf_keys(*sub, dotted, out);
    } else {
      out.push_back(dotted);
    }
  }
}

TEST(KeyReference, TheDocumentIsTheCommandsOutput) {
  const auto printed = testing::run_sphwall("keys");
  ASSERT_EQ(printed.exit_code, 0) << printed.output;
  const std::string page = read(testing::source_dir() / "docs" / "scene-keys.md");
  EXPECT_EQ(page, printed.output)
      << "docs/scene-keys.md is out of date: regenerate it with `sphwall keys > docs/scene-keys.md`";
  EXPECT_EQ(printed.output, key_reference(Catalogue().parameters()));
}

TEST(KeyReference, EveryKeyOfTheCasesIsInIt) {
  const ParameterTable params = Catalogue().parameters();
  const std::string page = key_reference(params);
  int scenes = 0, keys = 0;
  for (const auto& entry : fs::recursive_directory_iterator(testing::source_dir() / "cases")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".toml" || name.find(".sweep.") != std::string::npos) continue;
    std::vector<std::string> found;
    leaf_keys(toml::parse_file(entry.path().string()), "", found);
    ++scenes;
    for (const auto& key : found) {
      ++keys;
      const ParamSpec* spec = params.find(key);
      ASSERT_NE(spec, nullptr) << entry.path() << ": " << key;
      const auto dot = spec->key.rfind('.');
      const std::string last = dot == std::string::npos ? spec->key : spec->key.substr(dot + 1);
      EXPECT_NE(page.find("| `" + last + "` |"), std::string::npos) << key;
    }
  }
  EXPECT_GT(scenes, 20);  // 29 scene files when this was written; sweep files have keys of their own
  EXPECT_GT(keys, 500);
}

}  // namespace
}  // namespace sphwall
