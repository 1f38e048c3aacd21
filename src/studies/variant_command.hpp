// The `sphwall run` command line of one variant, as the local runner executes it and as the
// Slurm and GNU parallel job lists write it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "studies/variants.hpp"

namespace sphwall {

// The running sphwall executable.
std::filesystem::path own_executable();

// argv of `sphwall run SCENE -o DIR/NAME --overwrite --quiet [--report] [--threads T] --set ...`,
// or of `sphwall run --resume DIR/NAME --quiet [--report] [--threads T]` for a variant to resume;
// threads 0 leaves the thread count to OpenMP (OMP_NUM_THREADS).
std::vector<std::string> variant_arguments(const Variant& variant,
                                           const std::filesystem::path& sweep_folder, int threads);

// One shell word: quoted with single quotes when it holds anything but safe characters.
std::string shell_quote(const std::string& word);

// The arguments as one shell command line.
std::string shell_command(const std::vector<std::string>& arguments);

}  // namespace sphwall
