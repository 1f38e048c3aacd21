#include "checks/design_checks_json.hpp"

#include <cmath>
#include <numbers>

#include "contract/run_folder.hpp"

namespace sphwall {

namespace {

namespace key = contract::summary::design;

constexpr char kMethodText[] =
    "trial wedge (Coulomb's plane wedge over the scene's ground, the critical tension crack, "
    "wall friction); sliding and overturning by paper eq. 31; the middle third; "
    "slope by Bishop's simplified circles and plane slips; bearing resistance by EN 1997-1 Annex D "
    "where the wall stands on soil; beside them the same factors under the at-rest thrust K0 "
    "sigma_v the run starts from; docs/method.md sections 19, 22, 22a, 22c, 23.";

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("inf");
}
nlohmann::json point(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }
double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

nlohmann::json slope_json(const SlopeSafety& s, const RetainedGround& ground) {
  namespace sk = key::slope;
  nlohmann::json out = {{sk::kFactor, number(s.factor)}, {sk::kMethod, s.method}};
  if (s.circle_factor) {
    out[sk::kCircle] = {{sk::kCentre, point(s.circle.centre)},
                        {sk::kRadius, s.circle.radius},
                        {sk::kEntry, point(s.circle.entry)},
                        {sk::kExit, point(s.circle.exit)},
                        {sk::kFactor, number(*s.circle_factor)}};
  }
  if (s.plane_factor) {
    const Vec2 d = s.plane.exit - s.plane.entry;
    out[sk::kPlane] = {{sk::kEntry, point(s.plane.entry)},
                       {sk::kExit, point(s.plane.exit)},
                       {sk::kAngle, degrees(std::atan2(-d.y(), d.x()))},
                       {sk::kFactor, number(*s.plane_factor)}};
  }
  if (s.level) return out;
  const Vec2 exit = s.method == kBishopMethod ? s.circle.exit : s.plane.exit;
  const WedgeProblem& w = ground.wedge;
  const double back_x = w.heel.x() + (exit.y() - w.heel.y()) / std::tan(w.back_angle());
  out[sk::kPosition] = exit.x() >= ground.heel.x() ? sk::kAtWall : sk::kInFrontOfWall;
  out[sk::kExitDistanceToWall] = std::max(0.0, back_x - exit.x());
  return out;
}

// The values of one gravity level (the keys of its own name in the design object).
nlohmann::json level_json(const ChecksAtGravity& c, const DesignChecks& d) {
  const double unit_gravity = d.unit_gravity;
  const ActiveThrust& t = c.thrust.thrust;
  return {
      {key::kGravity, c.gravity},
      {key::kGravityOverG, c.gravity / unit_gravity},
      {key::kActiveForce, t.thrust},
      {key::kTensionCrackDepth, tension_crack_depth(d.ground.wedge.soil, c.gravity)},
      {key::kSlipAngle, t.soil_stands ? nlohmann::json() : nlohmann::json(degrees(t.slip_angle))},
      {key::kSlidingFactor, number(c.wall.sliding)},
      {key::kOverturningFactor, number(c.wall.overturning)},
      {key::kSlopeFactor, c.slope.found ? number(c.slope.factor) : nlohmann::json()},
      {key::kMiddleThirdPass, c.wall.middle_third},
      {key::kToePressure, number(c.wall.toe_pressure)},
      {key::kActiveForceHorizontal, t.horizontal},
      {key::kAtRestForceHorizontal, c.at_rest_thrust.thrust.horizontal},
      {key::kAtRestSlidingFactor, number(c.at_rest_wall.sliding)},
      {key::kAtRestOverturningFactor, number(c.at_rest_wall.overturning)},
      {key::kBearingFactor, c.bearing ? number(c.bearing->factor) : nlohmann::json()},
      {key::kAtRestBearingFactor,
       c.at_rest_bearing ? number(c.at_rest_bearing->factor) : nlohmann::json()}};
}

// The bearing check at the design g (§22c), or why there is none.
nlohmann::json bearing_json(const DesignChecks& d) {
  namespace bk = key::bearing;
  const auto& soil = d.ground.foundation;
  if (!soil || !d.design.bearing) {
    return {{bk::kApplies, false},
            {bk::kNote, "the wall stands on a fixed boundary, not on soil: there is no bearing "
                        "resistance to check (EN 1997-1 Annex D needs a soil under the base)"}};
  }
  const BearingResistance& b = *d.design.bearing;
  return {{bk::kApplies, true},
          {bk::kMethod, b.drained ? "EN 1997-1 Annex D, drained (D.4), strip"
                                  : "EN 1997-1 Annex D, undrained (D.3), strip"},
          {bk::kMaterial, soil->material},
          {bk::kFrictionAngle, degrees(soil->friction_angle)},
          {bk::kCohesion, soil->cohesion},
          {bk::kOverburdenDepth, soil->overburden_depth},
          {bk::kDrained, b.drained},
          {bk::kEffectiveWidth, b.effective_width},
          {bk::kNq, b.n_q},
          {bk::kNc, b.n_c},
          {bk::kNgamma, b.n_gamma},
          {bk::kIq, b.i_q},
          {bk::kIc, b.i_c},
          {bk::kIgamma, b.i_gamma},
          {bk::kBaseNormal, d.design.wall.base_normal},
          {bk::kResistance, b.resistance},
          {bk::kFactor, number(b.factor)},
          {bk::kAtRestResistance, d.design.at_rest_bearing->resistance},
          {bk::kAtRestFactor, number(d.design.at_rest_bearing->factor)}};
}

nlohmann::json critical_json(const CriticalGravity& c, double unit_gravity) {
  namespace ck = key::critical;
  if (!c.gravity) return {{ck::kNote, c.note}};
  return {{key::kGravity, *c.gravity},
          {key::kGravityOverG, *c.gravity / unit_gravity},
          {ck::kTimes, c.times}};
}

}  // namespace

nlohmann::json to_json(const DesignChecks& d) {
  nlohmann::json out = {{key::kMethod, kMethodText},
                        {key::kSoilMaterial, d.ground.soil_material},
                        {key::kMessages, d.messages}};
  if (!d.computed()) {
    out[key::kStatus] = key::status::kNotComputed;
    return out;
  }
  out[key::kStatus] = key::status::kComputed;
  const RetainedGround& g = d.ground;
  out[key::kSoilStrength] = to_json(g.soil_strengths);
  const ActiveThrust& t = d.design.thrust.thrust;
  const WallStability& w = d.design.wall;
  const double height = g.wedge.retained_height();
  const double gamma = g.wedge.soil.density * d.design_gravity;
  out[key::kUnitGravity] = d.unit_gravity;
  out[key::kDesignGravity] = d.design_gravity;
  out[key::kRetainedHeight] = height;
  out[key::kWallFrictionAngle] = degrees(g.wedge.wall_friction);
  out[key::kWallAdhesion] = g.wedge.wall_adhesion;
  if (d.coulomb_ka) out[key::kKaCoulomb] = *d.coulomb_ka;
  out[key::kKaTrialWedge] = 2.0 * t.thrust / (gamma * height * height);
  out[key::kTensionCrackDepth] = tension_crack_depth(g.wedge.soil, d.design_gravity);
  out[key::kSoilStands] = t.soil_stands;
  out[key::kSlipAngle] = t.soil_stands ? nlohmann::json() : nlohmann::json(degrees(t.slip_angle));
  out[key::kWedgeWeight] = t.weight;
  out[key::kActiveForce] = t.thrust;
  out[key::kAdhesionForce] = t.adhesion;
  out[key::kActiveForceHorizontal] = t.horizontal;
  out[key::kActiveForceVertical] = t.vertical;
  out[key::kActiveForceHeight] = d.design.thrust.application_height;
  out[key::kAtRestCoefficient] = g.at_rest_coefficient;
  out[key::kAtRestForceHorizontal] = d.design.at_rest_thrust.thrust.horizontal;
  out[key::kAtRestForceVertical] = d.design.at_rest_thrust.thrust.vertical;
  out[key::kAtRestForceHeight] = d.design.at_rest_thrust.application_height;
  out[key::kAtRestSlidingFactor] = number(d.design.at_rest_wall.sliding);
  out[key::kAtRestOverturningFactor] = number(d.design.at_rest_wall.overturning);
  {
    namespace el = key::elastic;
    const auto part = [&](const ElasticWallThrust& e, const WallStability& s) {
      if (!e.computed) return nlohmann::json{{el::kWhyNot, e.why_not}};
      return nlohmann::json{{el::kHorizontal, e.horizontal},
                            {el::kVertical, e.vertical},
                            {el::kHeight, e.application_height},
                            {el::kSliding, number(s.sliding)},
                            {el::kOverturning, number(s.overturning)}};
    };
    out[key::kElasticAtRest] = {{el::kFrictional, part(d.elastic_frictional, d.elastic_frictional_wall)},
                                {el::kRough, part(d.elastic_rough, d.elastic_rough_wall)},
                                {el::kSmooth, part(d.elastic_smooth, d.elastic_smooth_wall)},
                                {el::kElementSize, d.elastic_element_size},
                                {el::kNodes, d.elastic_rough.nodes}};
  }
  out[key::kWallWeight] = w.weight;
  out[key::kCentroidToToe] = g.wall.centroid_to_toe;
  out[key::kSlidingFactor] = number(w.sliding);
  out[key::kSlidingMinimum] = d.sliding_minimum;
  out[key::kSlidingPass] = w.sliding >= d.sliding_minimum;
  out[key::kSlidingResistance] = w.sliding_resistance;
  out[key::kSlidingThrough] = w.slides_through_soil ? "soil" : "interface";
  out[key::kOverturningFactor] = number(w.overturning);
  out[key::kOverturningMinimum] = d.overturning_minimum;
  out[key::kOverturningPass] = w.overturning >= d.overturning_minimum;
  out[key::kBaseResultantFromToe] = w.resultant_from_toe;
  out[key::kBaseEccentricity] = w.eccentricity;
  out[key::kMiddleThirdLimit] = g.wall.base_width / 6.0;
  out[key::kMiddleThirdPass] = w.middle_third;
  out[key::kToePressure] = number(w.toe_pressure);
  out[key::kHeelPressure] = number(w.heel_pressure);
  out[key::kBearing] = bearing_json(d);
  namespace wk = key::wedge;
  nlohmann::json& wedge = out[key::kCriticalWedge];
  wedge = {{wk::kHeel, point(g.wedge.heel)}, {wk::kContactTop, point(g.wedge.contact_top)}};
  if (!t.soil_stands) {  // the critical wedge, where there is one
    wedge[wk::kSlipEnd] = point(t.slip_end);
    wedge[wk::kCrackTop] = point(t.crack_top);
    wedge[wk::kApplicationPoint] = point(d.design.thrust.application_point);
    wedge[wk::kAtBackLimit] = t.at_back_limit;
  }
  if (d.design.slope.found) {
    out[key::kSlopeFactor] = number(d.design.slope.factor);
    out[key::kSlope] = slope_json(d.design.slope, g);
  }
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& level : d.levels) levels.push_back(level_json(level, d));
  out[key::kLevels] = levels;
  nlohmann::json curve = nlohmann::json::object();
  for (const auto& c : d.curve) {
    const nlohmann::json level = level_json(c, d);
    for (const auto& [name, value] : level.items()) curve[name].push_back(value);
  }
  out[key::kCurve] = curve;
  namespace ck = key::critical;
  out[key::kCriticalGravity] = {{ck::kSliding, critical_json(d.sliding, d.unit_gravity)},
                                {ck::kOverturning, critical_json(d.overturning, d.unit_gravity)},
                                {ck::kSlope, critical_json(d.slope, d.unit_gravity)},
                                {ck::kAtRestSliding, critical_json(d.at_rest_sliding, d.unit_gravity)},
                                {ck::kAtRestOverturning,
                                 critical_json(d.at_rest_overturning, d.unit_gravity)}};
  if (d.ground.foundation) {
    out[key::kCriticalGravity][ck::kBearing] = critical_json(d.bearing, d.unit_gravity);
    out[key::kCriticalGravity][ck::kAtRestBearing] = critical_json(d.at_rest_bearing, d.unit_gravity);
  }
  return out;
}

nlohmann::json to_json(const SoilStrengths& s) {
  namespace sk = key::strength;
  return {{sk::kMatch, std::string(name_of(s.match))},
          {sk::kFrictionAngle, degrees(s.run.friction_angle)},
          {sk::kCohesion, s.run.cohesion},
          {sk::kSceneFrictionAngle, degrees(s.scene.friction_angle)},
          {sk::kSceneCohesion, s.scene.cohesion},
          {sk::kDiffersFromScene, s.differ()}};
}

}  // namespace sphwall
