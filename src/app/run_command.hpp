// `sphwall run` and `sphwall check`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "contract/run_folder.hpp"

namespace sphwall {

// The command's exit codes (kOk, kBadInput, ...) are the output contract's.
using enum contract::ExitCode;

struct RunOptions {
  std::filesystem::path scene;
  std::filesystem::path output;
  std::vector<std::string> overrides;
  int threads = 0;  // 0: auto, the cores idle at the start (core/thread_choice.hpp); else that many
  bool overwrite = false;
  bool quiet = false;
  std::filesystem::path resume;  // --resume OUT: continue that run from OUT/checkpoint.h5
};

int run_command(const RunOptions& options);
// Builds a fresh run's simulation as run_command would, and runs and writes nothing: kOk, or
// kBadInput with the scene's diagnostics on stderr.
int check_run(const RunOptions& options);
// Validates the scene; prints it resolved, or with `limit_equilibrium` the design checks of each
// wall as JSON (a list, one object per wall, as summary.json's design_checks, with its
// `seismic` object where the scene shakes), or `as_text` as tables.
int check_command(const std::filesystem::path& scene, const std::vector<std::string>& overrides,
                  bool limit_equilibrium, bool as_text = false);

}  // namespace sphwall
