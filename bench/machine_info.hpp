// What a benchmark ran on: CPU, cores, OS, compiler, build, date and source version.
#pragma once

#include <nlohmann/json.hpp>

namespace sphwall::bench {

nlohmann::json machine_info();

}  // namespace sphwall::bench
