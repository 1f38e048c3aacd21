// The bad-input corpora (tests/bad_scenes, tests/bad_sweeps): one mistake per file, whose
// header lines say what the message must contain ("# expect: ...") and where it must point
// ("# at: line:column").
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sphwall::testing {

// The stems of the .toml files of `folder`, sorted.
inline std::vector<std::string> corpus_names(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The rest of the first line of `file` that starts with `tag`, or "".
inline std::string header_value(const std::filesystem::path& file, const std::string& tag) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(tag, 0) == 0) return line.substr(tag.size());
  }
  return {};
}

}  // namespace sphwall::testing
