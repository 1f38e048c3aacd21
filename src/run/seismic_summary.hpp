// The seismic checks of a shaken scene's wall as summary.json's `seismic` object holds them
// (docs/method.md §28, §28b), from the scene alone: what `sphwall check --limit-equilibrium`
// prints before any run and what a run's summary adds its own figures to.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "checks/design_checks.hpp"
#include "checks/seismic_checks.hpp"
#include "model/effects/ground_motion.hpp"
#include "model/scene.hpp"

namespace sphwall {

struct SeismicScene {
  SeismicChecks checks;
  nlohmann::json json;  // every key of summary::seismic that needs no run
};

SeismicScene seismic_scene(const Scene& scene, const DesignChecks& checks,
                           const GroundMotion& motion);

// One carried thrust's object (summary::seismic::kUnderRunThrust's keys); with the run's
// displacement, its ratio to Newmark's.
nlohmann::json carried_thrust_json(const CarriedThrustYield& y, std::optional<double> run);
// Where the run's displacement lies against the two Newmark displacements it is to be compared
// with (docs/method.md §28b): the one under the active thrust and the one under the thrust the
// run's wall carried at the motion's start (`under_run_thrust`, carried_thrust_json's object).
std::string compare_with_newmark(double run, double active_newmark,
                                 const nlohmann::json& under_run_thrust);
// run / the object's Newmark displacement, or null where it has none.
nlohmann::json run_over(const nlohmann::json& carried, double run);

}  // namespace sphwall
