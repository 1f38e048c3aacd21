// sphwall study SCENE --refine dx1,dx2,dx3 [-o DIR] [--vary key=v1,v2,...]... [--set k=v]...
//   [--jobs N] [--threads T] [--reference-run DIR]...
// sphwall study SCENE --ensemble N [--perturbation A] [--ensemble-dx DX] [--refine ...] [-o DIR]
//   [--set k=v]...
// What accuracy costs in time: the scene run at several resolutions (each a normal run folder
// under DIR/runs/), once with the scene's own settings and once for every varied setting; the
// quantities of interest of each run with their error (against the analytical value where the
// case has one, else against a Richardson extrapolation from the three finest runs), the
// observed order of convergence and the wall time, in DIR/study.json and DIR/study.csv, and the
// error against wall time in DIR/plots/error_vs_cost.png. With --ensemble, N runs more at the
// finest dx (the scene's own without --refine; --ensemble-dx another), seeds 1..N of the
// lattice perturbation, under DIR/ensemble/seed_K/, and the spread of each quantity over them
// in study.json's "ensemble" (app/study_ensemble.hpp). With --jobs N the runs go N at a time,
// each a `sphwall run` process (app/study_runs.hpp): the same runs, the same results. With
// --reference-run DIR, a finished run of the scene at another dx joins the baseline's
// refinement without running again (app/study_reference_runs.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sphwall {

struct StudyOptions {
  std::filesystem::path scene;
  std::filesystem::path output = "study";
  std::string refine;                 // "dx1,dx2,dx3"; empty: no refinement
  std::optional<int> ensemble;        // N runs differing by the seed; none: no ensemble
  double perturbation = 1e-9;         // the ensemble's sph.position_perturbation (relative to dx)
  std::optional<double> ensemble_dx;  // the ensemble's dx (m); none: the finest of --refine
  std::vector<std::string> vary;      // "key=v1,v2" (short keys: h_over_dx, cfl, kernel)
  std::vector<std::string> overrides;
  // --reference-run DIR: finished runs of the scene carried into the baseline's refinement
  // (app/study_reference_runs.hpp)
  std::vector<std::filesystem::path> reference_runs;
  int threads = 0;  // per run; 0: auto (one run at a time) or the cores shared out (--jobs)
  int jobs = 1;     // runs at a time: 1 in this process, more as `sphwall run` processes
  bool quiet = false;
};

int study_command(const StudyOptions& options);

}  // namespace sphwall
