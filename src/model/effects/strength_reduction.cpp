#include "model/effects/strength_reduction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "contract/run_folder.hpp"
#include "model/component.hpp"

namespace sphwall {

bool is_strength_reduction_trial(const Scene& scene) {
  return !scene.section("fos").points("monitor").empty();
}

double reduction_factor_at(const StrengthReductionSpec& spec, double time) {
  const double settling = std::min(1.0, spec.factor);
  if (time < spec.reduce_time) return settling;
  const double share =
      spec.ramp_time > 0.0 ? std::min(1.0, (time - spec.reduce_time) / spec.ramp_time) : 1.0;
  return settling + (spec.factor - settling) * share;
}

StrengthReduction::StrengthReduction(StrengthReductionSpec spec,
                                     StrengthReductionCriterion criterion,
                                     std::vector<std::size_t> monitor_slots,
                                     std::vector<Vec2> monitor_starts)
    : spec_(std::move(spec)),
      criterion_(std::move(criterion)),
      monitor_slots_(std::move(monitor_slots)),
      monitor_starts_(std::move(monitor_starts)),
      at_reduction_(monitor_slots_.size(), Vec2::Zero()) {}

void StrengthReduction::kick(StepContext& ctx, double) {
  const auto& x = ctx.particles.position;
  if (!captured_ && ctx.time >= spec_.reduce_time) {
    captured_ = true;
    for (std::size_t k = 0; k < monitor_slots_.size(); ++k) at_reduction_[k] = x[monitor_slots_[k]];
  }
  displacement_ = 0.0;
  for (std::size_t k = 0; captured_ && k < monitor_slots_.size(); ++k) {
    displacement_ = std::max(displacement_, (x[monitor_slots_[k]] - at_reduction_[k]).norm());
  }
}

void StrengthReduction::adjust_materials(double time,
                                         std::vector<std::unique_ptr<Material>>& materials) {
  const double factor = reduction_factor_at(spec_, time);
  if (factor == factor_now_) return;
  factor_now_ = factor;
  for (const int m : spec_.materials) materials[static_cast<std::size_t>(m)]->reduce_strength(factor);
}

std::vector<SeriesColumn> StrengthReduction::series_columns() const {
  return {{contract::column::kStrengthFactor, "-"}, {contract::column::kMonitorDisplacement, "m"}};
}

void StrengthReduction::append_series(std::vector<double>& row) const {
  row.push_back(factor_now_);
  row.push_back(displacement_);
}

void StrengthReduction::save_state(EffectState& out) const {
  std::vector<double> slots, at;
  for (std::size_t k = 0; k < monitor_slots_.size(); ++k) {
    slots.push_back(static_cast<double>(monitor_slots_[k]));
    at.push_back(at_reduction_[k].x());
    at.push_back(at_reduction_[k].y());
  }
  out.arrays["monitor_slots"] = slots;
  out.arrays["monitor_at_reduction"] = at;
  out.arrays["monitor"] = {captured_ ? 1.0 : 0.0, displacement_};
}

void StrengthReduction::restore_state(const EffectState& in) {
  const std::size_t n = monitor_slots_.size();
  const auto& slots = in.get("monitor_slots", n);
  const auto& at = in.get("monitor_at_reduction", 2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    monitor_slots_[k] = static_cast<std::size_t>(slots[k]);
    at_reduction_[k] = {at[2 * k], at[2 * k + 1]};
  }
  const auto& m = in.get("monitor", 2);
  captured_ = m[0] != 0.0;
  displacement_ = m[1];
  // The materials follow from the time: the solver's next adjustment sets them.
  factor_now_ = 1.0;
}

void StrengthReduction::reorder_soil(const std::vector<int>& order) {
  std::vector<std::size_t> slot_now(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) slot_now[static_cast<std::size_t>(order[k])] = k;
  for (auto& s : monitor_slots_) s = slot_now[s];
}

namespace {

void declare(Declarations& d) {
  d.real("factor", "-", "1.0", {0.0, 100.0, true},
         "strength reduction factor F of the trial: c/F and tan φ/F (docs/method.md §24)");
  d.real("reduce_time", "s", "0.0", {0.0, 1e9},
         "the soil keeps its full strength until this time (settling), then is reduced");
  d.real("ramp_time", "s", "0.0", {0.0, 1e9},
         "F grows linearly from 1 to factor over this time after reduce_time (0: at once)");
  d.add("materials", ParamType::String, "-", "\"\"",
        "the soils reduced, comma-separated names (\"\": every material with a strength)");
  d.add("monitor", ParamType::PointList, "m", "[]",
         "monitoring points, [[x, y], ...]: the soil particles starting nearest to them are "
         "followed (the crest, the wall's top); none: no strength-reduction trial");
  d.real("window", "s", "0.5", {0.0, 1e9, true},
         "the trial fails if the monitored particle still moves more than growth_limit over "
         "the last `window` of the run");
  d.real("growth_limit", "m", "0.01", {0.0, 1e9, true},
         "displacement of the monitored particle allowed over the final window of a standing "
         "trial");
  d.real("displacement_limit", "m", "0.0", {0.0, 1e9},
         "the trial fails if a monitored particle moved more than this since reduce_time, "
         "even when it came to rest again (a slide that stopped); 0: no such limit");
  d.real("wall_sliding_limit", "-", "0.01", {0.0, 1e3, true},
         "a wall that slides more than this times its height after reduce_time fails the trial");
  d.real("wall_tilt_limit", "deg", "1.0", {0.0, 90.0, true},
         "a wall that tilts more than this after reduce_time fails the trial");
}

std::optional<std::string> implied(const Scene& scene) {
  if (!is_strength_reduction_trial(scene)) return std::nullopt;
  return "implied by [fos]";
}

std::vector<int> reduced_materials(const Scene& scene, const Section& s) {
  const auto has_strength = [](const MaterialSpec& m) {
    return m.friction_angle > 0.0 || m.cohesion > 0.0;
  };
  std::vector<int> out;
  const std::string names = s.text("materials");
  if (names.find_first_not_of(" ,") == std::string::npos) {
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
      if (has_strength(scene.materials[m])) out.push_back(static_cast<int>(m));
    }
    if (out.empty()) {
      throw SceneError({{s.where("monitor"),
                         "the scene has no material with a strength (friction_angle or "
                         "cohesion): strength reduction needs a drucker_prager soil"}});
    }
    return out;
  }
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name.empty()) continue;
    const auto it = std::find_if(scene.materials.begin(), scene.materials.end(),
                                 [&](const MaterialSpec& m) { return m.name == name; });
    if (it == scene.materials.end() || !has_strength(*it)) {
      throw SceneError({{s.where("materials"),
                         fmt::format("'{}' is {} of the scene; name materials with a strength "
                                     "(friction_angle or cohesion)",
                                     name, it == scene.materials.end() ? "no material"
                                                                       : "a material without "
                                                                         "a strength")}});
    }
    out.push_back(static_cast<int>(it - scene.materials.begin()));
  }
  return out;
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Scene& scene = ctx.scene;
  const Section s = scene.section("fos");
  StrengthReductionSpec spec{s.real("factor"), s.real("reduce_time"), s.real("ramp_time"),
                             reduced_materials(scene, s)};
  StrengthReductionCriterion criterion{s.points("monitor"), s.real("window"),
                                       s.real("growth_limit"), s.real("displacement_limit"),
                                       s.real("wall_sliding_limit"), s.real("wall_tilt_limit")};
  const double judged_from = spec.reduce_time + spec.ramp_time;
  if (judged_from + criterion.window > scene.end_time * (1.0 + 1e-12)) {
    throw SceneError({{s.where("window"),
                       fmt::format("the final window of {:g} s begins before the reduction is "
                                   "complete at t = {:g} s (time.end = {:g} s); shorten window, "
                                   "reduce_time or ramp_time, or lengthen the run",
                                   criterion.window, judged_from, scene.end_time)}});
  }
  const ParticleSet& p = ctx.particles;
  if (p.soil_count() == 0) {
    throw SceneError({{s.where("monitor"), "the scene has no soil to monitor"}});
  }
  std::vector<std::size_t> slots;
  std::vector<Vec2> starts;
  for (const Vec2& point : criterion.monitor_points) {
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < p.soil_count(); ++i) {
      if ((p.position[i] - point).squaredNorm() < (p.position[nearest] - point).squaredNorm()) {
        nearest = i;
      }
    }
    if ((p.position[nearest] - point).norm() > 2.0 * scene.dx) {
      throw SceneError({{s.where("monitor"),
                         fmt::format("no soil particle within 2 dx of the monitoring point "
                                     "({:g}, {:g}); the nearest stands at ({:g}, {:g}): put the "
                                     "point on the soil (its crest, or behind the wall's top)",
                                     point.x(), point.y(), p.position[nearest].x(),
                                     p.position[nearest].y())}});
    }
    slots.push_back(nearest);
    starts.push_back(p.position[nearest]);
  }
  return one_effect(
      std::make_unique<StrengthReduction>(std::move(spec), std::move(criterion), std::move(slots),
                                          std::move(starts)),
      reason);
}

}  // namespace

EffectComponent strength_reduction_component() {
  return {.name = "strength_reduction",
          .meaning = "c/F and tan φ/F from a time on, for a factor-of-safety trial, and the "
                     "displacement of a monitored particle (docs/method.md §24)",
          .listable = false, .placement = Placement::Last, .table = "fos",
          .declare = declare, .implied = implied, .build = build};
}

}  // namespace sphwall
