// summary.json's design_checks: the keys of the limit-equilibrium checks of the scene as
// built, which run/ writes and report/, app/ and studies/ read (summary_keys.hpp includes it).
//
// Header only, without dependencies: part of the output folder's contract (run_folder.hpp).
#pragma once

namespace sphwall::contract::summary {

// The limit-equilibrium checks of the scene as built (checks/design_checks, docs/method.md
// §19, §22–23): the trial wedge over the ground behind the wall, the wall's sliding,
// overturning and bearing, the slope's global stability, at the design gravity (the schedule's
// largest g) in the object itself, at each gravity of the schedule in `levels`, along it in
// `curve`, and the critical g of each factor in `critical_gravity`. A factor without a
// denominator (no thrust) is the string "inf". Without a check (no soil behind the wall, a
// water table, ...) the object holds only status "not computed" and the messages saying why.
inline constexpr char kDesignChecks[] = "design_checks";
namespace design {
inline constexpr char kMethod[] = "method";
inline constexpr char kStatus[] = "status";
namespace status {
inline constexpr char kComputed[] = "computed";
inline constexpr char kNotComputed[] = "not computed";
}  // namespace status
inline constexpr char kMessages[] = "messages";  // why not, the assumptions, the findings
inline constexpr char kSoilMaterial[] = "soil_material";
// The strength the checks use: the run's soil's (docs/method.md §8a), beside the scene's.
inline constexpr char kSoilStrength[] = "soil_strength";
namespace strength {
inline constexpr char kMatch[] = "match";  // materials.NAME.strength_match
inline constexpr char kFrictionAngle[] = "friction_angle_deg";
inline constexpr char kCohesion[] = "cohesion_Pa";
inline constexpr char kSceneFrictionAngle[] = "scene_friction_angle_deg";
inline constexpr char kSceneCohesion[] = "scene_cohesion_Pa";
inline constexpr char kDiffersFromScene[] = "differs_from_scene";
inline constexpr char kMaterial[] = "material";  // in summary::kSoilStrengths
}  // namespace strength
inline constexpr char kUnitGravity[] = "unit_gravity_m_per_s2";  // 1 g of the schedule
inline constexpr char kDesignGravity[] = "design_gravity_m_per_s2";
// The height from the heel to where the wall's back meets the ground surface.
inline constexpr char kRetainedHeight[] = "retained_height_m";
inline constexpr char kWallFrictionAngle[] = "wall_friction_angle_deg";  // δ
inline constexpr char kWallAdhesion[] = "wall_adhesion_Pa";              // c_w
// Coulomb's closed form, only for a planar cohesionless backfill that has one (β ≤ φ).
inline constexpr char kKaCoulomb[] = "ka_coulomb";
inline constexpr char kKaTrialWedge[] = "ka_trial_wedge";              // 2 E_a / (γ H²)
inline constexpr char kTensionCrackDepth[] = "tension_crack_depth_m";  // z_c = 2c/(γ√K_a)
// Every slip plane from the heel lies within z_c, or every wedge holds by itself: no thrust.
inline constexpr char kSoilStands[] = "soil_stands";
inline constexpr char kSlipAngle[] = "slip_angle_deg";  // ρ of the critical plane (null: none)
inline constexpr char kWedgeWeight[] = "wedge_weight_N_per_m";
inline constexpr char kActiveForce[] = "active_force_N_per_m";  // E_a, at δ to the back's normal
inline constexpr char kAdhesionForce[] = "adhesion_force_N_per_m";  // C_w, along the back
// The soil's force on the wall (E_a and C_w): towards the toe, downward, its height on the back.
inline constexpr char kActiveForceHorizontal[] = "active_force_horizontal_N_per_m";
inline constexpr char kActiveForceVertical[] = "active_force_vertical_N_per_m";
inline constexpr char kActiveForceHeight[] = "active_force_height_m";
// The at-rest thrust the run starts from (checks/at_rest_thrust, docs/method.md §22a): K0 of
// the run's initial stress, its horizontal and vertical parts and height, and the wall's
// sliding and overturning factors under it (at every g the same without surcharge).
inline constexpr char kAtRestCoefficient[] = "at_rest_coefficient_K0";
inline constexpr char kAtRestForceHorizontal[] = "at_rest_force_horizontal_N_per_m";
inline constexpr char kAtRestForceVertical[] = "at_rest_force_vertical_N_per_m";
inline constexpr char kAtRestForceHeight[] = "at_rest_force_height_m";
inline constexpr char kAtRestSlidingFactor[] = "at_rest_sliding_factor";
inline constexpr char kAtRestOverturningFactor[] = "at_rest_overturning_factor";
// The at-rest thrust of an elastic solution of the ground as built (checks/elastic_ground,
// docs/method.md §22b), with the wall's factors under it, at the design g: an object
// {"frictional": {...}, "rough": {...}, "smooth": {...}, "element_size_m", "nodes"} (the wall
// at its soil friction, bonded, frictionless) whose parts hold
// "horizontal_N_per_m", "vertical_N_per_m", "height_m", "sliding_factor", "overturning_factor".
inline constexpr char kElasticAtRest[] = "elastic_at_rest";
namespace elastic {
inline constexpr char kFrictional[] = "frictional";
inline constexpr char kRough[] = "rough";
inline constexpr char kSmooth[] = "smooth";
inline constexpr char kElementSize[] = "element_size_m";
inline constexpr char kNodes[] = "nodes";
inline constexpr char kHorizontal[] = "horizontal_N_per_m";
inline constexpr char kVertical[] = "vertical_N_per_m";
inline constexpr char kHeight[] = "height_m";
inline constexpr char kSliding[] = "sliding_factor";
inline constexpr char kOverturning[] = "overturning_factor";
inline constexpr char kWhyNot[] = "not_computed_because";
}  // namespace elastic
inline constexpr char kWallWeight[] = "wall_weight_N_per_m";
inline constexpr char kCentroidToToe[] = "centroid_to_toe_m";
inline constexpr char kSlidingFactor[] = "sliding_factor";
inline constexpr char kSlidingMinimum[] = "sliding_minimum";
inline constexpr char kSlidingPass[] = "sliding_pass";
inline constexpr char kSlidingResistance[] = "sliding_resistance_N_per_m";  // R_s, eq. 22c.3
inline constexpr char kSlidingThrough[] = "sliding_through";  // "interface" (μ V) or "soil"
inline constexpr char kOverturningFactor[] = "overturning_factor";
inline constexpr char kOverturningMinimum[] = "overturning_minimum";
inline constexpr char kOverturningPass[] = "overturning_pass";
// Bearing: the base resultant's distance from the toe and eccentricity e from the base's middle
// (positive towards the toe), the middle third |e| ≤ b/6, and the base pressures.
inline constexpr char kBaseResultantFromToe[] = "base_resultant_from_toe_m";
inline constexpr char kBaseEccentricity[] = "base_eccentricity_m";
inline constexpr char kMiddleThirdLimit[] = "middle_third_limit_m";  // b/6
inline constexpr char kMiddleThirdPass[] = "middle_third_pass";
inline constexpr char kToePressure[] = "toe_pressure_Pa";
inline constexpr char kBearingFactor[] = "bearing_factor";  // R/V (EN 1997-1 Annex D), or null
inline constexpr char kAtRestBearingFactor[] = "at_rest_bearing_factor";
inline constexpr char kBearing[] = "bearing";  // the check at the design g, or why there is none
namespace bearing {
inline constexpr char kApplies[] = "applies";
inline constexpr char kNote[] = "note";
inline constexpr char kMaterial[] = "foundation_material";
inline constexpr char kFrictionAngle[] = "friction_angle_deg";
inline constexpr char kCohesion[] = "cohesion_Pa";
inline constexpr char kOverburdenDepth[] = "overburden_depth_m";
inline constexpr char kDrained[] = "drained";
inline constexpr char kEffectiveWidth[] = "effective_width_m";
inline constexpr char kNq[] = "n_q";
inline constexpr char kNc[] = "n_c";
inline constexpr char kNgamma[] = "n_gamma";
inline constexpr char kIq[] = "i_q";
inline constexpr char kIc[] = "i_c";
inline constexpr char kIgamma[] = "i_gamma";
inline constexpr char kResistance[] = "resistance_N_per_m";
inline constexpr char kBaseNormal[] = "base_normal_N_per_m";
inline constexpr char kFactor[] = "factor";
inline constexpr char kAtRestResistance[] = "at_rest_resistance_N_per_m";
inline constexpr char kAtRestFactor[] = "at_rest_factor";
inline constexpr char kMethod[] = "method";
}  // namespace bearing
inline constexpr char kHeelPressure[] = "heel_pressure_Pa";
// The slope's least factor of safety (a number; the surface that gives it in `slope`).
inline constexpr char kSlopeFactor[] = "slope_factor";
// Points [x, y] (m, the scene's frame) of the critical wedge, for drawing it (heel and contact
// top only when the soil stands).
inline constexpr char kCriticalWedge[] = "critical_wedge";
namespace wedge {
inline constexpr char kHeel[] = "heel";
inline constexpr char kContactTop[] = "contact_top";  // where the back meets the surface
inline constexpr char kSlipEnd[] = "slip_end";        // the crack's foot (or the daylight point)
inline constexpr char kCrackTop[] = "crack_top";      // on the surface above it
inline constexpr char kApplicationPoint[] = "application_point";  // of the thrust, on the back
// The critical plane is the flattest that still meets the surface: the soil's end bounds it.
inline constexpr char kAtBackLimit[] = "at_back_limit";
}  // namespace wedge
inline constexpr char kSlope[] = "slope";
namespace slope {
inline constexpr char kFactor[] = "factor_of_safety";  // the least of circle and plane
inline constexpr char kMethod[] = "method";            // which gave it
inline constexpr char kCircle[] = "circle";            // {centre, radius_m, entry, exit, factor}
inline constexpr char kPlane[] = "plane";              // {entry, exit, angle_deg, factor}
inline constexpr char kCentre[] = "centre";
inline constexpr char kRadius[] = "radius_m";
inline constexpr char kEntry[] = "entry";
inline constexpr char kExit[] = "exit";
inline constexpr char kAngle[] = "angle_deg";
// Where the critical surface ends: on the ground in front of the wall, or on the soil the wall
// holds ("at the wall"); its horizontal distance from the wall's back at the exit's height.
inline constexpr char kPosition[] = "position";
inline constexpr char kInFrontOfWall[] = "in front of the wall";
inline constexpr char kAtWall[] = "at the wall";
inline constexpr char kExitDistanceToWall[] = "exit_distance_to_wall_m";
}  // namespace slope
// At each gravity the schedule's points name (ascending): objects with kGravity, kGravityOverG
// and the keys above of the same name (active force, crack, slip angle, the three factors, the
// middle third, the toe pressure, the active and at-rest horizontal forces and the at-rest
// factors).
inline constexpr char kLevels[] = "levels";
inline constexpr char kGravity[] = "gravity_m_per_s2";
inline constexpr char kGravityOverG[] = "gravity_over_g";
// Along the schedule, from its least to its largest g: the same keys, each an array.
inline constexpr char kCurve[] = "curve";
// The g at which each factor falls to 1: {gravity_m_per_s2, gravity_over_g, times_s} or, when
// none was found between 0.05 g and 20 g, {note}; times_s: when the schedule's g(t) rises to it
// within the run (empty: never).
inline constexpr char kCriticalGravity[] = "critical_gravity";
namespace critical {
inline constexpr char kSliding[] = "sliding";
inline constexpr char kOverturning[] = "overturning";
inline constexpr char kSlope[] = "slope";
inline constexpr char kAtRestSliding[] = "at_rest_sliding";
inline constexpr char kAtRestOverturning[] = "at_rest_overturning";
inline constexpr char kBearing[] = "bearing";
inline constexpr char kAtRestBearing[] = "at_rest_bearing";
inline constexpr char kTimes[] = "times_s";
inline constexpr char kNote[] = "note";
}  // namespace critical
inline constexpr char kSimulated[] = "simulated";  // the simulated outcome beside the checks:
namespace simulated {
inline constexpr char kMaxAbsDisplacementX[] = "max_abs_displacement_x_m";
inline constexpr char kMaxAbsTilt[] = "max_abs_tilt_deg";
inline constexpr char kSlid[] = "slid";
inline constexpr char kTilted[] = "tilted";
}  // namespace simulated
// The run's horizontal thrust on the wall against the trial wedge's active one, along the
// schedule (run/thrust_along_run): a list, one entry per g of the checks' curve that the run
// reached after the gauge zero.
inline constexpr char kThrustAlongRun[] = "thrust_along_run";
namespace thrust_along_run {
inline constexpr char kTime[] = "time_s";  // when g(t) first reached the entry's g
inline constexpr char kRunThrust[] = "run_horizontal_thrust_N_per_m";  // mean over the window
inline constexpr char kWedgeThrust[] = "wedge_horizontal_thrust_N_per_m";
inline constexpr char kRatio[] = "ratio";  // run / wedge; "inf" when the wedge gives none
inline constexpr char kAtRestThrust[] = "at_rest_horizontal_thrust_N_per_m";  // §22a
// (run − active)/(at rest − active): 0 at the active state, 1 at rest (null: no span).
inline constexpr char kPosition[] = "position_active_0_at_rest_1";
inline constexpr char kWindow[] = "window_s";  // the averaging window after each time
}  // namespace thrust_along_run
}  // namespace design

}  // namespace sphwall::contract::summary
