// Declaration-driven checks of a parsed scene table: unknown keys, types, ranges, required
// keys; fills in defaults so that the table holds every parameter as used.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "scene/diagnostics.hpp"
#include "scene/parameters.hpp"

namespace sphwall {

SourceLocation location_of(const toml::node& node, const std::string& fallback_file);

// Checks `root` against `params`; appends problems to `errors`; inserts defaults.
void validate_and_fill(toml::table& root, const ParameterTable& params, const std::string& file,
                       std::vector<Diagnostic>& errors);

}  // namespace sphwall
