// `sphwall sweep SWEEP.toml -o DIR [--jobs N] [--threads T] [--emit slurm|parallel]`.
#pragma once

#include <filesystem>
#include <string>

namespace sphwall {

struct SweepOptions {
  std::filesystem::path sweep_file;
  std::filesystem::path output;
  int jobs = 1;     // variants run at a time
  int threads = 0;  // per variant; 0: the cores shared out over the jobs
  std::string emit;  // "", "slurm" or "parallel": write job lists instead of running
  bool quiet = false;
};

// Exit code: 0 every variant completed (or job lists written), 2 bad sweep file or folder
// (nothing run), 3 a variant failed (the others still run; the report shows which).
int sweep_command(const SweepOptions& options);

// `sphwall report DIR` for a sweep folder. Exit code 0, or 2 when its files are unreadable.
int sweep_report_command(const std::filesystem::path& sweep_folder);

}  // namespace sphwall
