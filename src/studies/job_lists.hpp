// A sweep's variants as jobs for a cluster's own scheduler: a Slurm array script or a GNU
// parallel job list. Running `sphwall sweep` again afterwards finds them finished and writes
// the sweep report.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "studies/variants.hpp"

namespace sphwall {

// DIR/sweep.slurm: `sbatch DIR/sweep.slurm` runs one array task per variant, each with
// `threads` CPUs (OMP_NUM_THREADS from SLURM_CPUS_PER_TASK). Returns the file written.
// `afterwards`: the command whose rerun writes the report, as the script's comment names it;
// `kind`: what the runs belong to, "sweep" (its variants) or "strength-reduction search" (its
// trials).
std::filesystem::path write_slurm_script(
    const std::vector<const Variant*>& variants, const std::filesystem::path& sweep_folder,
    const std::string& title, int threads,
    const std::string& afterwards = "`sphwall sweep` with the same sweep file and folder",
    const std::string& kind = "sweep");

// DIR/jobs.txt: one command line per variant, for `parallel --jobs N < DIR/jobs.txt`.
std::filesystem::path write_parallel_jobs(const std::vector<const Variant*>& variants,
                                          const std::filesystem::path& sweep_folder, int threads);

}  // namespace sphwall
