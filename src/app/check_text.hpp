// `sphwall check --limit-equilibrium --format text`: a wall's design checks, and its seismic
// checks where the scene shakes, as tables a person reads, from the JSON the command prints
// otherwise (so the two carry the same numbers).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sphwall {

// `wall`: one element of the command's JSON array (design checks, and "seismic" if shaken).
std::string checks_as_text(const nlohmann::json& wall, std::size_t index);

}  // namespace sphwall
