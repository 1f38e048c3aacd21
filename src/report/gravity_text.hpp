// How a report names a run's gravity: "1 g", "gravity ramped from 1 g to 3 g".
#pragma once

#include <string>
#include <toml++/toml.h>

namespace sphwall::report {

// From gravity.schedule (multiples of g) and the effects list of scene.resolved.toml.
std::string gravity_text(const toml::table& resolved_scene);

}  // namespace sphwall::report
