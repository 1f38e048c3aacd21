// A run folder the renderer cannot use (missing or malformed file): the command reports it as
// bad input (exit code 2), not as an internal error.
#pragma once

#include <stdexcept>

namespace sphwall::render {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sphwall::render
