// `sphwall fos SCENE.toml -o DIR [--set k=v]... [--range F_LO,F_HI] [--tolerance dF] [--jobs N]
// [--threads T] [--emit slurm|parallel] [--coarser K] [--quiet]`: the scene's factor of safety by strength
// reduction. Every trial is the scene run with c/F and tan φ/F (its [fos] table, fos.factor =
// F) into DIR/trials/F_x.xxxx/; the search (studies/fos_search) brackets the F at which the
// trials begin to fail; DIR/fos.json records it and DIR/report.html shows it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sphwall {

struct FosOptions {
  std::filesystem::path scene;
  std::filesystem::path output;
  std::vector<std::string> overrides;  // --set key=value of every trial
  std::string range = "0.5,3.0";       // "F_LO,F_HI"
  double tolerance = 0.02;             // the bracket's width at the end
  int jobs = 1;                        // trials run at a time
  int threads = 0;                     // per trial; 0: the cores shared out over the jobs
  std::string emit;                    // "", "slurm" or "parallel": the next round's job list
  bool quiet = false;
  // Once the factor is found, the same search at dx × coarser into DIR/coarser/, so that the
  // report shows what the factor's accuracy costs; 0: none.
  double coarser = 2.0;
};

// Exit code: 0 the factor of safety found (or a job list written), 2 bad input (nothing run),
// 3 no factor in the range (F_LO fails or F_HI stands) or a trial left no verdict.
int fos_command(const FosOptions& options);

// `sphwall report DIR` for a search folder (DIR/fos.json). Exit code 0, or 2 when its files
// are unreadable.
int fos_report_command(const std::filesystem::path& fos_folder);

}  // namespace sphwall
