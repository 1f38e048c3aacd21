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
// The figures drawn in the study's plots/, by file name (report/study_plots.hpp).
inline constexpr char kPlots[] = "plots";
inline constexpr char kScene[] = "scene";          // the scene file, as given
inline constexpr char kRefine[] = "refine";        // the spacings of --refine (m), in its order
inline constexpr char kOverrides[] = "overrides";  // --set key=value of every run
// Each variant of the refinement (the scene's own settings first, "baseline"), with its runs.
inline constexpr char kVariants[] = "variants";
namespace variant {
inline constexpr char kName[] = "name";  // kBaseline, or the --vary setting "key=value"
inline constexpr char kBaseline[] = "baseline";
inline constexpr char kOverrides[] = "overrides";  // its --set key=value beyond the study's
// One object a spacing, in kRefine's order, then (the baseline's) the runs carried in:
inline constexpr char kRuns[] = "runs";
namespace run {
inline constexpr char kDx[] = "dx";                // m
inline constexpr char kFolder[] = "run_folder";    // relative to study.json
inline constexpr char kParticles[] = "particles";  // the run's soil particles
// A run the study did not run but carried in (sphwall study --reference-run DIR), absent for
// its own runs: its kFolder is "" and its wall_seconds null (neither is the study's).
inline constexpr char kReference[] = "reference_run";
namespace reference {
inline constexpr char kSource[] = "source";  // DIR, as given
inline constexpr char kBuild[] = "build";    // the build that ran it (its summary's git_sha)
inline constexpr char kDate[] = "date";      // when it finished (its summary's date)
// Whether its scene.resolved.toml is the study's scene at its dx, line for line; when not, the
// first line that differs, and the run's status is kSceneDiffers (no fit counts it).
inline constexpr char kSceneMatches[] = "scene_matches";
inline constexpr char kFirstDifference[] = "first_difference";
inline constexpr char kSceneDiffers[] = "scene_differs";
}  // namespace reference
// Beside these, the run's figures under the summary's keys (summary_keys.hpp: status, steps,
// wall_seconds, ...).
inline constexpr char kQuantities[] = "qoi";  // name → the block below
namespace quantity {
inline constexpr char kValue[] = "value";
inline constexpr char kExact[] = "exact";  // the analytical value; null: none
inline constexpr char kError[] = "error";  // against kExact or Richardson's value; null: none
}  // namespace quantity
}  // namespace run
}  // namespace variant
// Per variant: quantity → its fit over dx (docs/method.md §27).
inline constexpr char kConvergence[] = "convergence";
namespace fit {
inline constexpr char kMethod[] = "method";  // "exact" (against the analytical value), "richardson"
inline constexpr char kOrder[] = "order";    // observed order of the errors; null: none
inline constexpr char kReferenceValue[] = "reference_value";  // exact value or Richardson's f_∞
inline constexpr char kNote[] = "note";                       // why no order
inline constexpr char kUncertainty[] = "discretisation_uncertainty";  // the block uncertainty::*
inline constexpr char kNextHalving[] = "next_halving";  // the block next_halving::*; null: no law
}  // namespace fit
// The discretisation uncertainty of Celik et al. 2008 (checks/discretisation_uncertainty.hpp).
namespace uncertainty {
inline constexpr char kKind[] = "kind";  // one of kind::*
namespace kind {
inline constexpr char kMonotone[] = "monotone";
inline constexpr char kOscillatory[] = "oscillatory";
inline constexpr char kDivergent[] = "divergent";
inline constexpr char kUnchanged[] = "unchanged";
inline constexpr char kFinestAgree[] = "finest_agree";  // φ1 = φ2 ≠ φ3
inline constexpr char kTooFew[] = "too_few";
}  // namespace kind
inline constexpr char kSpacings[] = "spacings";  // the three used, finest first (dx in m, or C)
inline constexpr char kValues[] = "values";      // the quantity at each
inline constexpr char kRatio21[] = "refinement_ratio_21";
inline constexpr char kRatio32[] = "refinement_ratio_32";
inline constexpr char kConvergenceRatio[] = "convergence_ratio";  // R = ε21/ε32
inline constexpr char kObservedOrder[] = "observed_order";        // p
inline constexpr char kExtrapolatedValue[] = "extrapolated_value";  // φ_ext
inline constexpr char kApproximateRelativeError[] = "approximate_relative_error";    // e_a
inline constexpr char kExtrapolatedRelativeError[] = "extrapolated_relative_error";  // e_ext
inline constexpr char kGciFine[] = "gci_fine";        // relative; monotone only
inline constexpr char kUncertainty[] = "uncertainty";  // U, absolute, in the quantity's unit
inline constexpr char kBandLow[] = "band_low";
inline constexpr char kBandHigh[] = "band_high";
inline constexpr char kCoarserOrder[] = "coarser_order";  // p of the three coarsest, 4+ runs
}  // namespace uncertainty
// What one more halving of the finest spacing (or Courant number) would cost and remove.
namespace next_halving {
inline constexpr char kSpacing[] = "spacing";            // half the finest
inline constexpr char kWallSeconds[] = "wall_seconds";   // from the cost law
inline constexpr char kErrorRemoved[] = "expected_error_removed";  // |φ_ext − φ1| (1 − 2^−p)
}  // namespace next_halving
// Per variant: the cost law t = a dx^−k of its completed runs' wall times.
inline constexpr char kCost[] = "cost";
namespace cost {
inline constexpr char kExponent[] = "exponent";  // k
inline constexpr char kScale[] = "scale";        // a, in s at h = 1
}  // namespace cost
// With --vary cfl=...: the same over the Courant number at the finest dx; absent otherwise.
inline constexpr char kTimeStep[] = "time_step_convergence";
namespace time_step {
inline constexpr char kDx[] = "dx";
inline constexpr char kCourant[] = "cfl";            // the Courant numbers, finest first
inline constexpr char kQuantities[] = "quantities";  // name → {uncertainty, next_halving}
}  // namespace time_step
// Each refinement run's summary.json gains this block once its study is fitted: the study's
// file relative to the run, and quantity → its uncertainty block over dx.
inline constexpr char kRunUncertainty[] = "discretisation_uncertainty";
inline constexpr char kRunStudy[] = "study";
inline constexpr char kRunQuantities[] = "quantities";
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
inline constexpr char kWallSeconds[] = "wall_seconds";  // the run's, from its summary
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
