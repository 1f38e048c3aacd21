#include "studies/job_lists.hpp"

#include <fmt/format.h>

#include "contract/run_folder.hpp"
#include "core/atomic_file.hpp"
#include "studies/variant_command.hpp"

namespace sphwall {

namespace fs = std::filesystem;

fs::path write_slurm_script(const std::vector<const Variant*>& variants, const fs::path& folder,
                            const std::string& title, int threads, const std::string& afterwards,
                            const std::string& kind) {
  std::string job_name = "sphwall";
  for (char c : title) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      job_name += static_cast<char>(std::tolower(c));
    else if (job_name.back() != '-')
      job_name += '-';
  }
  const fs::path logs = fs::absolute(folder / contract::kLogsFolder);
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# {} {} of the {} \"{}\": submit with `sbatch {}`.\n"
      "# Afterwards {} writes the report.\n"
      "#SBATCH --job-name={}\n"
      "#SBATCH --array=0-{}\n"
      "#SBATCH --cpus-per-task={}\n"
      "#SBATCH --output={}/slurm_%a.log\n"
      "set -euo pipefail\n"
      "mkdir -p {}\n"
      "export OMP_NUM_THREADS=${{SLURM_CPUS_PER_TASK:-{}}}\n"
      "commands=(\n",
      variants.size(), kind == "sweep" ? "variants" : "trials", kind, title, shell_quote(fs::absolute(folder / contract::kSlurmScript).string()),
      afterwards, job_name, variants.size() - 1, threads, shell_quote(logs.string()),
      shell_quote(logs.string()), threads);
  for (const Variant* v : variants) {
    script += "  " + shell_quote(shell_command(variant_arguments(*v, folder, 0))) + "\n";
  }
  script += ")\nbash -c \"${commands[$SLURM_ARRAY_TASK_ID]}\"\n";
  const fs::path file = folder / contract::kSlurmScript;
  write_text_atomically(file, script);
  fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return file;
}

fs::path write_parallel_jobs(const std::vector<const Variant*>& variants, const fs::path& folder,
                             int threads) {
  std::string jobs;
  for (const Variant* v : variants) {
    jobs += shell_command(variant_arguments(*v, folder, threads)) + "\n";
  }
  const fs::path file = folder / contract::kJobList;
  write_text_atomically(file, jobs);
  return file;
}

}  // namespace sphwall
