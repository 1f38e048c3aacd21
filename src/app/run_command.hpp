// `sphwall run` and `sphwall check`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sphwall {

// Exit codes of the command (design.md). A run stopped by SIGINT or SIGTERM exits with
// 128 + the signal number (130, 143) after writing its checkpoint.
enum ExitCode : int { kOk = 0, kInternalError = 1, kBadInput = 2, kNumericalFailure = 3 };

struct RunOptions {
  std::filesystem::path scene;
  std::filesystem::path output;
  std::vector<std::string> overrides;
  int threads = 0;  // 0: OpenMP's default
  bool overwrite = false;
  bool quiet = false;
  std::filesystem::path resume;  // --resume OUT: continue that run from OUT/checkpoint.h5
};

int run_command(const RunOptions& options);
int check_command(const std::filesystem::path& scene, const std::vector<std::string>& overrides);

}  // namespace sphwall
