// The variants of a sweep: one scene file plus --set overrides each, named after their values.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "studies/sweep_spec.hpp"

namespace sphwall {

struct Variant {
  std::string name;                    // folder name under the sweep folder
  std::filesystem::path scene;         // absolute
  std::vector<std::string> overrides;  // "key=value", as `sphwall run --set` takes them
  std::vector<const SweepValue*> values;  // one per dimension, into the spec
  // Its folder holds an unfinished run of this very scene with a checkpoint: continue it
  // (`sphwall run --resume`) instead of starting again.
  bool resume = false;
  bool report = true;  // the run writes its report.html (`sphwall run --report`)
};

// Product: every combination, the last dimension varying fastest. Zip: the i-th values
// together. Names join the values' names with "__" (zip: the first dimension's name only).
// Throws SceneError when two variants would share a folder name.
std::vector<Variant> expand_variants(const SweepSpec& spec);

// Loads every variant's scene with its overrides, so that a bad value is refused before
// anything runs; throws SceneError naming the sweep file's value and the scene's complaint.
// Returns each variant's scene.resolved.toml text, to tell a finished variant from a changed one.
std::vector<std::string> check_variants(const SweepSpec& spec, const std::vector<Variant>& variants);

}  // namespace sphwall
