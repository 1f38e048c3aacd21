#include "run/load_stages.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contract/series_columns.hpp"
#include "contract/summary_keys.hpp"
#include "model/effects/gravity.hpp"
#include "model/effects/ground_shaking.hpp"
#include "model/effects/local_damping.hpp"
#include "model/effects/rayleigh_damping.hpp"
#include "model/effects/velocity_damping.hpp"
#include "run/json_number.hpp"

namespace sphwall {

namespace {

namespace st = contract::summary::stage;

template <class T>
const T* find_effect(const TimeLoop& loop) {
  for (const auto& e : loop.effects()) {
    if (const auto* t = dynamic_cast<const T*>(e.effect.get())) return t;
  }
  return nullptr;
}

// The last series row at or before t (the row that closes a stage ending at t).
std::size_t row_at(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t + 1e-9);
  return it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
}

nlohmann::json quasi_static_stages(const Scene& scene, const LocalDamping& damping,
                                   const TimeSeries& series, double run_end) {
  const LocalDampingRule& rule = damping.rule();
  const double from = rule.from, until = std::min(rule.until, run_end);
  std::vector<double> ends;
  for (const auto& [t, factor] : gravity_schedule(scene).factors) {
    if (t > from && t < until) ends.push_back(t);
  }
  ends.push_back(until);
  const auto time = series.column(contract::column::kTime);
  const auto energy = series.column(contract::column::kKineticEnergy);
  const auto ratio = series.column(contract::column::kUnbalancedForceRatio);
  const auto ratio_max = series.column(contract::column::kUnbalancedForceRatioMax);
  const bool in_equilibrium = damping.advance() == LoadAdvance::Equilibrium;
  const auto held = in_equilibrium ? series.column(contract::column::kHeldTime)
                                   : std::vector<double>{};
  nlohmann::json out = nlohmann::json::array();
  double begin = from;
  double held_before = 0.0;
  for (double end : ends) {
    nlohmann::json s = {{st::kKind, st::kind::kQuasiStatic},
                        {st::kFrom, begin},
                        {st::kUntil, end},
                        {st::kDamping,
                         {{st::damping::kKind, st::damping::kLocal},
                          {st::damping::kFactor, rule.factor}}},
                        {st::kRatioTarget, damping.ratio_target()},
                        {st::kMassScale, rule.inertia},
                        {st::kAdvance, in_equilibrium ? st::advance::kEquilibrium
                                                      : st::advance::kSchedule}};
    if (in_equilibrium) {
      if (damping.wall_speed_target() > 0.0) s[st::kWallSpeedTarget] = damping.wall_speed_target();
      s[st::kHoldLimit] = damping.hold_limit();
      s[st::kHoldsLetGo] = damping.holds().let_go;
    }
    if (!time.empty()) {
      const std::size_t k = row_at(time, end);
      s[st::kEndTime] = time[k];
      s[st::kEndKineticEnergy] = energy[k];
      s[st::kEndRatio] = finite_or_null(ratio[k]);
      s[st::kEndRatioMax] = finite_or_null(ratio_max[k]);
      s[st::kBelowTarget] = ratio[k] < damping.ratio_target();
      if (in_equilibrium && k < held.size()) {
        s[st::kHeldTime] = held[k] - held_before;
        held_before = held[k];
      }
    }
    out.push_back(s);
    begin = end;
  }
  return out;
}

}  // namespace

nlohmann::json load_stages(const Scene& scene, const TimeLoop& loop, const TimeSeries& series) {
  nlohmann::json out = nlohmann::json::array();
  if (const auto* v = find_effect<VelocityDamping>(loop)) {
    out.push_back({{st::kKind, st::kind::kSettling},
                   {st::kFrom, 0.0},
                   {st::kUntil, std::min(v->until(), loop.time())},
                   {st::kDamping,
                    {{st::damping::kKind, st::damping::kViscous}, {st::damping::kRate, v->rate()}}}});
  }
  if (const auto* d = find_effect<LocalDamping>(loop)) {
    for (auto& s : quasi_static_stages(scene, *d, series, loop.time())) out.push_back(s);
  }
  if (const auto* shaking = find_effect<GroundShaking>(loop)) {
    nlohmann::json damping = {{st::damping::kKind, st::damping::kNone}};
    if (const auto* r = find_effect<RayleighDamping>(loop)) {
      damping = {{st::damping::kKind, st::damping::kRayleighMass},
                 {st::damping::kDampingRatio, r->spec().damping_ratio},
                 {st::damping::kFrequency, r->spec().frequency},
                 {st::damping::kRate, r->spec().rate()}};
    }
    const GroundMotion& m = shaking->motion();
    out.push_back({{st::kKind, st::kind::kDynamic},
                   {st::kFrom, m.start},
                   {st::kUntil, std::min(m.end(), loop.time())},
                   {st::kDamping, damping}});
  }
  return out;
}

}  // namespace sphwall
