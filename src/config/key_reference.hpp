// The reference of every scene table and key, generated from the components' declarations
// (name, type, unit, default, range, meaning, the component that declares it): what `sphwall
// keys` prints and docs/scene-keys.md holds, so that the two cannot drift apart.
#pragma once

#include <string>

#include "config/parameters.hpp"

namespace sphwall {

// Markdown: one table per scene table, in declaration order.
std::string key_reference(const ParameterTable& params);

}  // namespace sphwall
