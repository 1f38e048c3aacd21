// One benchmark case: a scene at a particle count run for a fixed number of steps on a number
// of threads, measured from inside (step loop wall and CPU time, time per effect, neighbour
// search alone, bytes of the solver's arrays).
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sphwall::bench {

struct SolverCase {
  std::filesystem::path scene;
  double dx;                           // lattice spacing that gives the particle count
  std::size_t steps;
  int threads;
  std::vector<std::string> overrides;  // further --set key=value of the scene
};

// Runs the case in this process and returns its figures; throws on a bad scene.
nlohmann::json run_solver_case(const SolverCase& c);

}  // namespace sphwall::bench
