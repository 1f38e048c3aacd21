// The keys of a study's study.json (`sphwall study`) that its report reads: how its runs ran, and
// what its ensemble writes: the runs that differ only by the seed of the lattice perturbation,
// and the spread of each quantity over them (docs/method.md §26).
//
// Header only, without dependencies: part of the output folder's contract (run_folder.hpp).
#pragma once

#include <string>

namespace sphwall::contract {

// STUDY/ensemble/seed_K/: the run of seed K, a run folder.
inline constexpr char kEnsembleFolder[] = "ensemble";
inline std::string ensemble_seed_folder(long seed) { return "seed_" + std::to_string(seed); }

namespace study {
// The runs that ran at a time (--jobs, lowered to the runs and the cores; 1: one after another).
inline constexpr char kJobs[] = "jobs";
inline constexpr char kEnsemble[] = "ensemble";  // the block below, absent without --ensemble
namespace ensemble {
inline constexpr char kDx[] = "dx";                // the spacing every seed ran at (m)
inline constexpr char kAmplitude[] = "amplitude";  // sph.position_perturbation (relative to dx)
inline constexpr char kCount[] = "count";          // N, the runs asked for
inline constexpr char kSeeds[] = "seeds";          // [1, ..., N]: sph.perturbation_seed of each
inline constexpr char kThreshold[] = "threshold";  // the spread below which it is reproducible
inline constexpr char kRuns[] = "runs";            // one object a seed, in the order of kSeeds:
namespace run {
inline constexpr char kSeed[] = "seed";
inline constexpr char kFolder[] = "run_folder";  // "ensemble/seed_3", relative to study.json
inline constexpr char kStatus[] = "status";      // the run's summary status
inline constexpr char kQuantities[] = "qoi";     // name → value, from its summary.json
}  // namespace run
// Name → the statistics of that quantity over the completed runs that recorded it.
inline constexpr char kStatistics[] = "statistics";
namespace statistics {
inline constexpr char kCount[] = "count";  // the values it is taken over
inline constexpr char kMean[] = "mean";
inline constexpr char kStd[] = "std";  // sample standard deviation (n − 1); null below 2 values
inline constexpr char kMin[] = "min";
inline constexpr char kMax[] = "max";
inline constexpr char kRelativeSpread[] = "relative_spread";  // std / |mean|; null if undefined
inline constexpr char kVerdict[] = "verdict";                 // one of verdict::*
}  // namespace statistics
namespace verdict {
inline constexpr char kReproducible[] = "reproducible";  // relative spread below the threshold
inline constexpr char kChaotic[] = "chaotic";            // at or above it: quote the band
inline constexpr char kUndetermined[] = "undetermined";  // fewer than two values
}  // namespace verdict
// The relative spread std / |mean| below which a quantity is reproducible (docs/method.md §26).
inline constexpr double kReproducibleSpread = 0.10;
}  // namespace ensemble
}  // namespace study

}  // namespace sphwall::contract
