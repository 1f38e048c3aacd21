// Runs the sphwall executable from a test and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace sphwall::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs `executable` with `arguments`; `prefix` goes before it (e.g. "env -u DISPLAY ").
inline CommandResult run_executable(const std::filesystem::path& executable,
                                    const std::string& arguments, const std::string& prefix = "") {
  const std::string command = prefix + executable.string() + " " + arguments + " 2>&1";
  CommandResult result{-1, {}};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// The build's sphwall.
inline CommandResult run_sphwall(const std::string& arguments, const std::string& prefix = "") {
  return run_executable(SPHWALL_EXECUTABLE, arguments, prefix);
}

inline std::filesystem::path source_dir() { return SPHWALL_SOURCE_DIR; }

// A fresh, empty folder for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(SPHWALL_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

}  // namespace sphwall::testing
