#include "model/bodies/wall_spec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "model/bodies/wall_geometry.hpp"

namespace sphwall {

void declare_wall_parameters(Declarations& w) {
  using T = ParamType;
  w.add("heel", T::Point, "m", std::nullopt,
        "back-bottom corner of the wall, on the ground (or above it, to drop it); the toe lies "
        "base_width to the right");
  w.real("height", "m", std::nullopt, {0.0, 1000.0, true}, "wall height H");
  w.real("base_width", "m", std::nullopt, {0.0, 1000.0, true}, "base width b");
  w.real("top_width", "m", std::nullopt, {0.0, 1000.0, true},
         "top width t (≤ b; the back leans by b − t, the front is vertical)");
  w.real("density", "kg/m^3", "2400.0", {0.0, 30000.0, true}, "wall density (concrete)");
  w.real("base_friction", "-", "0.3", {0.0, 10.0},
         "Coulomb friction μ between wall base and ground, or the soil it stands on");
  w.real("base_adhesion", "Pa", "0.0", {0.0, 1e9},
         "adhesion between the wall's base and a soil foundation under it (docs/method.md §13)");
  w.real("soil_friction", "-", "0.0", {0.0, 10.0},
         "Coulomb friction tan δ between soil and wall back (0: smooth wall)");
  w.real("soil_adhesion", "Pa", "0.0", {0.0, 1e9},
         "adhesion c_w between soil and wall back: the shear the wall takes from a pressing "
         "particle is at most tan δ × its normal load + c_w dx (docs/method.md §13)");
  w.add("motion", T::Choice, "-", "\"free\"",
        "free (slides and rotates), fixed, no_sliding (the base sticks; it may still tip), or "
        "prescribed (moved by velocity_x, velocity_y and rotation_rate; docs/method.md §11a)")
      .choices = {"free", "fixed", "no_sliding", "prescribed"};
  auto history = [&](const char* key, const char* unit, const char* meaning) {
    auto& s = w.add(key, T::Schedule, unit, "[[0.0, 0.0]]", meaning);
    s.min = -100.0;
    s.max = 100.0;
  };
  history("velocity_x", "s, m/s",
          "a prescribed wall's pivot velocity, x, as [time, value] pairs (piecewise linear, held "
          "past the last)");
  history("velocity_y", "s, m/s", "a prescribed wall's pivot velocity, y, as [time, value] pairs");
  history("rotation_rate", "s, deg/s",
          "a prescribed wall's rotation rate about its pivot, positive leaning forward (as tilt), "
          "as [time, value] pairs");
  w.add("pivot", T::Choice, "-", "\"heel\"",
        "the point of a prescribed wall whose velocity is given and that it rotates about: "
        "heel, toe or centre_of_mass")
      .choices = {"heel", "toe", "centre_of_mass"};
  w.real("release_time", "s", "0.0", {0.0, 1e9},
         "the wall is held fixed until this time, then moves as `motion` says");
  w.real("zero_time", "s", "0.0", {0.0, 1e9},
         "displacement and tilt are measured from the wall's state at this time (gauges zeroed "
         "after settling)");
  w.real("tilt", "deg", "0.0", {-180.0, 180.0},
         "initial rotation about the heel, positive leaning forward (away from the soil)");
  w.real("contact_period", "s", "0.0", {0.0, 1e3},
         "oscillation period of the wall on its contact springs with the ground (docs/method.md "
         "§12); 0: 40 estimated time steps of the soil, or without soil 2π √(dx / (1000 g))");
  w.real("contact_distance_over_dx", "-", "0.25", {0.0, 2.0},
         "soil–wall penalty threshold d0 in units of dx (paper §2.4)");

  w.add("initial_velocity", T::Point, "m/s", "[0.0, 0.0]",
        "velocity of the wall's centre of mass when it is released (e.g. a block launched "
        "along an incline)");
  w.real("backfill_slope", "deg", "0.0", {0.0, 60.0},
         "slope β of the backfill surface behind the wall, for the design checks only");
}

WallSpec read_wall_spec(const Section& t, std::vector<Diagnostic>& errors) {
  WallSpec w;
  w.name = t.path().substr(t.path().find('.') + 1);
  w.heel = t.point("heel");
  w.where = t.where("heel");
  w.motion = t.text("motion");
  w.initial_velocity = t.point("initial_velocity");
  w.velocity_x = t.pairs("velocity_x");
  w.velocity_y = t.pairs("velocity_y");
  w.rotation_rate = t.pairs("rotation_rate");
  w.pivot = t.text("pivot");
  // The numbers, each under the key of its name.
  const std::pair<double WallSpec::*, const char*> numbers[] = {
      {&WallSpec::height, "height"},         {&WallSpec::base_width, "base_width"},
      {&WallSpec::top_width, "top_width"},   {&WallSpec::density, "density"},
      {&WallSpec::base_friction, "base_friction"}, {&WallSpec::soil_friction, "soil_friction"},
      {&WallSpec::soil_adhesion, "soil_adhesion"}, {&WallSpec::base_adhesion, "base_adhesion"},
      {&WallSpec::release_time, "release_time"},   {&WallSpec::zero_time, "zero_time"},
      {&WallSpec::contact_distance_over_dx, "contact_distance_over_dx"},
      {&WallSpec::backfill_slope, "backfill_slope"}, {&WallSpec::tilt, "tilt"},
      {&WallSpec::contact_period, "contact_period"}};
  for (const auto& [field, key] : numbers) w.*field = t.real(key);
  if (w.top_width > w.base_width) {
    errors.push_back({t.where("top_width"),
                      fmt::format("top width {:g} m of wall '{}' exceeds its base width {:g} m; "
                                  "use top_width <= base_width",
                                  w.top_width, w.name, w.base_width)});
  }
  return w;
}

double initial_angle(const WallSpec& w) { return -w.tilt * std::numbers::pi / 180.0; }

std::vector<Vec2> initial_outline(const WallSpec& w) {
  const double a = initial_angle(w);
  const double c = std::cos(a), s = std::sin(a);
  std::vector<Vec2> outline;
  for (const Vec2& v : WallShape{w.height, w.base_width, w.top_width}.polygon()) {
    outline.push_back(w.heel + Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()));
  }
  return outline;
}

}  // namespace sphwall
