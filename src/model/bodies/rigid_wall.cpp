#include "model/bodies/rigid_wall.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "contract/run_folder.hpp"
#include "core/geometry.hpp"
#include "core/parallel.hpp"
#include "core/time_step.hpp"
#include "model/bodies/wall_contact_state.hpp"
#include "model/effects/ground_shaking.hpp"
#include "model/component.hpp"

namespace sphwall {

namespace {

// "no_sliding" keeps the body free (it may still rotate about its toe and lift its heel);
// its base sticks instead: the Coulomb cap of the contact is removed.
WallMotion motion_of(const std::string& name) {
  if (name == "fixed") return WallMotion::Fixed;
  return name == "prescribed" ? WallMotion::Prescribed : WallMotion::Free;
}

double base_friction_of(const WallSpec& spec) {
  return spec.motion == "no_sliding" ? std::numeric_limits<double>::infinity() : spec.base_friction;
}

RigidBody make_body(const WallSpec& spec, const PolygonMass& mass) {
  RigidBody body;
  body.mass = spec.density * mass.area;
  body.inertia = spec.density * mass.polar_moment;
  body.angle = initial_angle(spec);
  body.position = spec.heel + body.rotation() * mass.centroid;
  body.motion = WallMotion::Fixed;  // until released
  return body;
}

// The polygon about the centre of mass, in the body frame.
std::vector<Vec2> body_polygon(const WallShape& shape, const PolygonMass& mass) {
  std::vector<Vec2> out;
  for (const Vec2& v : shape.polygon()) out.push_back(v - mass.centroid);
  return out;
}

// Whether the wall stands on its base on a boundary: heel and toe on one of its segments.
bool stands_on_a_boundary(const std::vector<Vec2>& outline,
                          const std::vector<FixedPolyline>& boundaries, double tolerance) {
  auto on_a_boundary = [&](const Vec2& x) {
    for (const auto& b : boundaries) {
      if (distance_to_polyline(b.points, x) <= tolerance) return true;
    }
    return false;
  };
  return on_a_boundary(outline[0]) && on_a_boundary(outline[1]);
}

constexpr double kStandardGravity = 9.80665;  // m/s², 1 g

constexpr const char* kVertexNames[] = {"heel", "toe", "front top", "back top"};

// The energy the wall may gain beyond its loads' work before the check calls it created: 5 %
// of the work done on it, or of lifting it by its height at 1 g, whichever is larger. The
// leapfrog's energy error on the contact springs is of order (ω Δt)² of their energy, well
// under this with 20 steps a period; an instability grows without bound past it.
constexpr double kCreatedEnergyFraction = 0.05;

}  // namespace

RigidWall::RigidWall(const WallSpec& spec, const ParticleSet& particles, std::size_t first_dummy,
                     std::size_t end_dummy, std::optional<GravitySchedule> gravity,
                     std::vector<FixedPolyline> boundaries, double reach, double dx,
                     double contact_period, std::size_t index)
    : spec_(spec),
      index_(index),
      shape_{spec.height, spec.base_width, spec.top_width},
      mass_(polygon_mass(shape_.polygon())),
      body_(make_body(spec, mass_)),
      body_polygon_(body_polygon(shape_, mass_)),
      initial_position_(body_.position),
      initial_angle_(body_.angle),
      contact_period_(contact_period),
      contact_(body_polygon_, std::move(boundaries), base_friction_of(spec), body_.mass,
               contact_period, reach),
      soil_(first_dummy, end_dummy, {spec.soil_friction, spec.soil_adhesion * dx},
            {base_friction_of(spec), spec.base_adhesion * dx}, spec.contact_distance_over_dx * dx),
      gravity_(std::move(gravity)),
      prescribed_(prescribed_motion_of(spec, body_polygon_, Vec2::Zero())),
      first_(first_dummy),
      end_(end_dummy) {
  // Start resting on the base: sunk by the static penetration M g(0) / k so the contact
  // carries the weight (and friction) from the first step instead of the wall dropping onto it.
  if (gravity_ && stands_on_a_boundary(outline(), contact_.boundaries(), 1e-9 * dx)) {
    body_.position.y() -= body_.mass * gravity_->at(0.0) / contact_.resting_stiffness();
    initial_position_ = body_.position;
  }
  // The dummies in the body frame: world offsets rotated back by the initial angle.
  const Mat2 back = body_.rotation().transpose();
  for (std::size_t j = first_; j < end_; ++j) {
    const std::size_t b = j - particles.soil_count();
    dummy_body_position_.push_back(back * (particles.position[j] - body_.position));
    dummy_body_normal_.push_back(back * particles.boundary_normal[b]);
    dummy_body_reflection_.push_back(back * particles.boundary_reflection[b] * back.transpose());
  }
}

std::vector<Vec2> RigidWall::outline() const {
  std::vector<Vec2> out;
  for (const Vec2& v : body_polygon_) out.push_back(body_.to_world(v));
  return out;
}

double RigidWall::reach() const {
  double reach = 0.0;
  for (const Vec2& v : body_polygon_) reach = std::max(reach, v.norm());  // body frame: CM at 0
  return reach;
}

void RigidWall::place_dummies(ParticleSet& p) const {
  const Mat2 r = body_.rotation();
  const std::size_t soil = p.soil_count();
  for (std::size_t k = 0; k < dummy_body_position_.size(); ++k) {
    const std::size_t j = first_ + k;
    p.position[j] = body_.position + r * dummy_body_position_[k];
    p.boundary_velocity[j - soil] = body_.velocity_at(p.position[j]);
    p.boundary_normal[j - soil] = r * dummy_body_normal_[k];
    p.boundary_reflection[j - soil] = r * dummy_body_reflection_[k] * r.transpose();
  }
}

void RigidWall::kick(StepContext& ctx, double half_dt) {
  if (!zeroed_ && ctx.time >= spec_.zero_time) {
    initial_position_ = body_.position;
    initial_angle_ = body_.angle;
    zeroed_ = true;
  }
  body_.motion = ctx.time >= spec_.release_time ? motion_of(spec_.motion) : WallMotion::Fixed;
  if (!released_ && body_.motion == WallMotion::Free) {
    body_.velocity = spec_.initial_velocity;
    released_ = true;
  }
  if (body_.motion == WallMotion::Prescribed) {
    // eq. 11a.1 at the middle of the step for the drift, at its end for the closing kick.
    prescribed_.move(closing_kick_ ? ctx.time : ctx.time + half_dt, body_);
  } else if (closing_kick_ && local_damping_.active(ctx.time)) {
    // eq. 15a.1 with the mid-step velocity V^{n+½}; the next step's opening kick takes the
    // same damped force, as the soil's does.
    body_.force.x() = local_damping_.damped(body_.force.x(), body_.velocity.x());
    body_.force.y() = local_damping_.damped(body_.force.y(), body_.velocity.y());
    body_.torque = local_damping_.damped(body_.torque, body_.angular_velocity);
    // eq. 15a.4: the stage's inertia β M and β I, the same damped force for both kicks.
    const double inverse_inertia = 1.0 / local_damping_.inertia_at(ctx.time);
    body_.force *= inverse_inertia;
    body_.torque *= inverse_inertia;
  }
  body_.kick(half_dt);
  if (!closing_kick_) return;
  // The step's closing kick: its forces are complete (whatever was added after this wall's
  // Forces phase included), so the energy account takes the step.
  closing_kick_ = false;
  // A held or a moved wall takes work from what holds or moves it: no energy account.
  if (body_.motion != WallMotion::Free) return;
  const Vec2 load = body_.force - contact_result_.force;
  const double load_torque = body_.torque - contact_result_.torque;
  if (!energy_.started()) {
    energy_.start(body_, contact_.stored_energy(), load, load_torque);
  } else {
    energy_.add_step(drift_dt_, drift_velocity_, drift_angular_velocity_, load, load_torque);
  }
}

void RigidWall::drift(StepContext& ctx, double dt) {
  drift_velocity_ = body_.velocity;
  drift_angular_velocity_ = body_.angular_velocity;
  drift_dt_ = dt;
  body_.drift(dt);
  place_dummies(ctx.particles);
}

void RigidWall::forces(StepContext& ctx) {
  time_ = ctx.time;
  load_ = soil_.apply(ctx, body_, outline(), spec_.heel.y());
  contact_result_ = contact_.evaluate(body_, ctx.dt);
  const double g = gravity_ ? gravity_->at(ctx.time) : 0.0;
  Vec2 weight(0.0, -body_.mass * g);
  // In a shaken ground's frame the inertia −M a_g(t) joins the weight, at the centre of mass
  // (eq. 28a.3).
  if (shaking_) weight -= body_.mass * shaking_->at(ctx.time);
  body_.force = load_.force + contact_result_.force + weight;
  body_.torque = load_.torque + contact_result_.torque;
  // Held: the base supplies whatever balances the rest; report that reaction.
  held_reaction_ = -(load_.force + weight);
  closing_kick_ = true;
}

WallSnapshot RigidWall::snapshot() const {
  WallSnapshot s;
  s.displacement = body_.position - initial_position_;
  s.tilt_deg = -(body_.angle - initial_angle_) * 180.0 / std::numbers::pi;
  s.velocity = body_.velocity;
  s.angular_velocity = body_.angular_velocity;
  // The thrust is the retained soil's: on a soil foundation the base's share is the base's.
  const BaseLoad& base = load_.base;
  s.thrust = load_.force - base.force;
  const double moment = load_.horizontal_moment - base.horizontal_moment;
  s.thrust_height = std::abs(s.thrust.x()) > 0.0 ? moment / s.thrust.x() : 0.0;
  const bool held = body_.motion == WallMotion::Fixed;
  s.base_normal = (held ? held_reaction_.y() : contact_result_.normal) + base.normal;
  s.base_friction =
      (held ? held_reaction_.x() : contact_result_.friction) + base.shear;
  s.gravity = gravity_ ? gravity_->at(time_) : 0.0;
  s.lowest_y = std::numeric_limits<double>::infinity();
  for (const Vec2& v : outline()) s.lowest_y = std::min(s.lowest_y, v.y());
  // How the wall stands: on the fixed boundaries its vertices touch, or on a foundation when
  // that carries more of it.
  s.contact_state = base.normal > contact_result_.normal ? classify_soil_base(base)
                                                         : classify_contact(contact_result_);
  return s;
}

std::vector<SeriesColumn> RigidWall::series_columns() const {
  const contract::WallColumns c = contract::wall_columns(index_);
  return {{c.dx, "m"},
          {c.dy, "m"},
          {c.tilt, "deg"},
          {c.vx, "m/s"},
          {c.vy, "m/s"},
          {c.omega, "rad/s"},
          {c.thrust_x, "N/m"},
          {c.thrust_y, "N/m"},
          {c.thrust_height, "m"},
          {c.base_normal, "N/m"},
          {c.base_friction, "N/m"},
          {c.lowest_y, "m"},
          {c.contact_state, "-"}};
}

void RigidWall::append_series(std::vector<double>& row) const {
  const WallSnapshot s = snapshot();
  for (double v :
       {s.displacement.x(), s.displacement.y(), s.tilt_deg, s.velocity.x(), s.velocity.y(),
        s.angular_velocity, s.thrust.x(), s.thrust.y(), s.thrust_height, s.base_normal,
        s.base_friction, s.lowest_y, static_cast<double>(static_cast<int>(s.contact_state))}) {
    row.push_back(v);
  }
}

std::optional<HealthViolation> RigidWall::check_health(const StepContext& ctx,
                                                       const HealthLimits& limits) const {
  const ParticleSet& p = ctx.particles;
  const std::vector<Vec2> world = outline();
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    bool near_wall = false;
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      near_wall = near_wall ||
                  (static_cast<std::size_t>(e.j) >= first_ && static_cast<std::size_t>(e.j) < end_);
    }
    if (!near_wall || !point_in_polygon(world, p.position[i])) continue;
    const double depth = nearest_edge(world, p.position[i]).distance;
    if (depth <= limits.max_penetration) continue;
    return HealthViolation{
        i,
        fmt::format("position ({:.4g}, {:.4g}) m lies {:.3g} m inside wall '{}'", p.position[i].x(),
                    p.position[i].y(), depth, spec_.name),
        "the soil-wall contact could not hold the load: lower time.cfl, or raise "
        "walls." +
            spec_.name + ".contact_distance_over_dx"};
  }
  return check_body(ctx, limits);
}

std::optional<HealthViolation> RigidWall::check_body(const StepContext&,
                                                     const HealthLimits& limits) const {
  const VertexDepth deepest = contact_.deepest_vertex(body_);
  if (deepest.depth > limits.max_penetration) {
    const std::string& boundary = contact_.boundaries()[deepest.polyline].name;
    const std::string where =
        deepest.vertex >= 0
            ? fmt::format("wall '{}', vertex {} ({})", spec_.name, deepest.vertex,
                          kVertexNames[deepest.vertex])
            : fmt::format("wall '{}', at a vertex of boundary '{}'", spec_.name, boundary);
    return HealthViolation{
        0,
        fmt::format("lies {:.3g} m inside boundary '{}' (bound health.max_penetration_over_dx "
                    "· dx = {:.3g} m)",
                    deepest.depth, boundary, limits.max_penetration),
        "the wall's contact with the ground is too soft for the load or the impact: lower "
        "walls." +
            spec_.name + ".contact_period (stiffer) or time.cfl",
        where};
  }
  if (!energy_.started()) return std::nullopt;
  const double created = energy_.created(body_, contact_.stored_energy());
  const double scale = std::max(energy_.gross_work(), body_.mass * kStandardGravity * spec_.height);
  if (created > kCreatedEnergyFraction * scale) {
    return HealthViolation{
        0,
        fmt::format("gained {:.3g} J/m that no load gave it ({:.2g} % of the {:.3g} J/m scale: "
                    "work done on it, or lifting it by its height at 1 g)",
                    created, 100.0 * created / scale, scale),
        "an unstable contact or time step: raise walls." + spec_.name +
            ".contact_period (softer contact) or lower time.cfl",
        fmt::format("wall '{}'", spec_.name)};
  }
  return std::nullopt;
}

void RigidWall::save_state(EffectState& out) const {
  out.arrays["body"] = {body_.position.x(), body_.position.y(),
                        body_.angle,        body_.velocity.x(),
                        body_.velocity.y(), body_.angular_velocity,
                        body_.force.x(),    body_.force.y(),
                        body_.torque,       body_.motion == WallMotion::Fixed ? 1.0 : 0.0};
  out.arrays["gauge_zero"] = {initial_position_.x(), initial_position_.y(), initial_angle_,
                              zeroed_ ? 1.0 : 0.0, released_ ? 1.0 : 0.0};
  out.arrays["load"] = {load_.force.x(), load_.force.y(), load_.torque, load_.horizontal_moment};
  std::vector<double> contact = {contact_result_.force.x(), contact_result_.force.y(),
                                 contact_result_.torque,    contact_result_.normal,
                                 contact_result_.friction,  held_reaction_.x(),
                                 held_reaction_.y()};
  for (const ContactPoint& c : contact_result_.points) {
    for (double v : {c.point.x(), c.point.y(), c.normal.x(), c.normal.y(), c.depth, c.normal_force,
                     c.tangential_force, c.sliding ? 1.0 : 0.0, static_cast<double>(c.body_vertex),
                     static_cast<double>(c.polyline)}) {
      contact.push_back(v);
    }
  }
  out.arrays["contact"] = std::move(contact);
  out.arrays["contact_springs"] = contact_.state();
  out.arrays["energy"] = energy_.state();
  out.arrays["drift"] = {drift_velocity_.x(), drift_velocity_.y(), drift_angular_velocity_,
                         drift_dt_, closing_kick_ ? 1.0 : 0.0};
  out.arrays["time"] = {time_};
}

void RigidWall::restore_state(const EffectState& in) {
  const auto& b = in.get("body", 10);
  body_.position = {b[0], b[1]};
  body_.angle = b[2];
  body_.velocity = {b[3], b[4]};
  body_.angular_velocity = b[5];
  body_.force = {b[6], b[7]};
  body_.torque = b[8];
  body_.motion = b[9] != 0.0 ? WallMotion::Fixed : WallMotion::Free;
  const auto& z = in.get("gauge_zero", 5);
  initial_position_ = {z[0], z[1]};
  initial_angle_ = z[2];
  zeroed_ = z[3] != 0.0;
  released_ = z[4] != 0.0;
  const auto& l = in.get("load", 4);
  load_.force = {l[0], l[1]};
  load_.torque = l[2];
  load_.horizontal_moment = l[3];
  const auto& c = in.get("contact");
  contact_result_ = {};
  contact_result_.force = {c[0], c[1]};
  contact_result_.torque = c[2];
  contact_result_.normal = c[3];
  contact_result_.friction = c[4];
  held_reaction_ = {c[5], c[6]};
  for (std::size_t k = 7; k + 10 <= c.size(); k += 10) {
    contact_result_.points.push_back({{c[k], c[k + 1]},
                                      {c[k + 2], c[k + 3]},
                                      c[k + 4],
                                      c[k + 5],
                                      c[k + 6],
                                      c[k + 7] != 0.0,
                                      static_cast<int>(c[k + 8]),
                                      static_cast<int>(c[k + 9])});
  }
  contact_.set_state(in.get("contact_springs"));
  energy_.set_state(in.get("energy", 7));
  const auto& d = in.get("drift", 5);
  drift_velocity_ = {d[0], d[1]};
  drift_angular_velocity_ = d[2];
  drift_dt_ = d[3];
  closing_kick_ = d[4] != 0.0;
  time_ = in.get("time", 1)[0];
}

namespace {

std::optional<std::string> implied(const Scene& scene) {
  if (scene.walls.empty()) return std::nullopt;
  return "implied by [walls]";
}

// The contact springs' period (outline_contact.hpp) when the scene leaves it automatic: 40
// estimated time steps of the soil, stiff (sub-millimetre settlement) yet resolved by the
// explicit integration; with no soil, the period at which the wall's weight sinks it by
// dx / 1000 (g / ω² = dx / 1000).
double automatic_contact_period(const BuildContext& ctx, double g) {
  const Scene& scene = ctx.scene;
  double c_max = 0.0;
  for (double c : ctx.particles.sound_speed) c_max = std::max(c_max, c);
  if (c_max > 0.0) return 40.0 * courant_time_step(scene.cfl, scene.smoothing_length(), c_max);
  return 2.0 * std::numbers::pi * std::sqrt(scene.dx / (1000.0 * (g > 0.0 ? g : kStandardGravity)));
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string&) {
  const Scene& scene = ctx.scene;
  std::optional<GravitySchedule> gravity;
  if (const auto* g = ctx.find<Gravity>()) gravity = g->schedule();
  std::optional<GroundMotion> shaking;
  if (const auto* s = ctx.find<GroundShaking>()) shaking = s->motion();
  std::vector<FixedPolyline> boundaries;
  double reach = 0.0;
  for (const auto& b : scene.boundaries) {
    boundaries.push_back({b.name, b.polyline});
    reach = std::max(reach, b.layers * scene.dx);
  }
  const double automatic = automatic_contact_period(ctx, gravity ? gravity->peak() : 0.0);
  std::vector<ActiveEffect> out;
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    const WallSpec& spec = scene.walls[w];
    const auto [first, end] = ctx.bodies.wall_dummies[w];
    const double period = spec.contact_period > 0.0 ? spec.contact_period : automatic;
    auto wall = std::make_unique<RigidWall>(spec, ctx.particles, first, end, gravity, boundaries,
                                            reach, scene.dx, period, w);
    if (shaking) wall->shake_with(*shaking);
    out.push_back(activate(std::move(wall), "implied by [walls." + spec.name + "]"));
  }
  return out;
}

}  // namespace

EffectComponent rigid_wall_component() {
  return {.name = "rigid_wall",
          .meaning =
              "a rigid retaining wall on the ground, loaded by the soil (docs/method.md "
              "§11–13)",
          .listable = false,
          .placement = Placement::Bodies,
          .table = "walls.*",
          .declare = declare_wall_parameters,
          .implied = implied,
          .build = build};
}

}  // namespace sphwall
