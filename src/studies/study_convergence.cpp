#include "studies/study_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "checks/convergence.hpp"
#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"

namespace sphwall {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;
namespace qoi_keys = contract::study::variant::run::quantity;

namespace {

using nlohmann::json;
namespace summary = contract::summary;
namespace study = contract::study;
namespace un = study::uncertainty;

json number_or_null(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json fit_to_json(const ConvergenceFit& f) {
  return {{study::fit::kMethod, f.method},
          {study::fit::kNote, f.note},
          {study::fit::kOrder, number_or_null(f.order)},
          {study::fit::kReferenceValue, number_or_null(f.reference_value)}};
}

// One more halving of the finest h: its cost from the law, and the error it would remove
// (a monotone series' error |φ_ext − φ1| falls by 2^p, eq. 27.5).
json next_halving(const DiscretisationUncertainty& u, const std::optional<CostLaw>& law,
                  double finest) {
  if (!law) return nullptr;
  json j = {{study::next_halving::kSpacing, 0.5 * finest},
            {study::next_halving::kWallSeconds, law->at(0.5 * finest)},
            {study::next_halving::kErrorRemoved, nullptr}};
  if (u.kind == ConvergenceKind::Monotone && u.extrapolated_value) {
    j[study::next_halving::kErrorRemoved] =
        std::abs(*u.extrapolated_value - u.values[0]) * (1.0 - std::pow(2.0, -*u.observed_order));
  }
  return j;
}

bool completed(const json& run) { return run[summary::kStatus] == summary::status::kCompleted; }

}  // namespace

json to_json(const DiscretisationUncertainty& u) {
  return {{un::kKind, convergence_kind_name(u.kind)},
          {un::kSpacings, u.spacings},
          {un::kValues, u.values},
          {un::kRatio21, number_or_null(u.ratio_21)},
          {un::kRatio32, number_or_null(u.ratio_32)},
          {un::kConvergenceRatio, number_or_null(u.convergence_ratio)},
          {un::kObservedOrder, number_or_null(u.observed_order)},
          {un::kExtrapolatedValue, number_or_null(u.extrapolated_value)},
          {un::kApproximateRelativeError, number_or_null(u.approximate_relative_error)},
          {un::kExtrapolatedRelativeError, number_or_null(u.extrapolated_relative_error)},
          {un::kGciFine, number_or_null(u.gci_fine)},
          {un::kUncertainty, number_or_null(u.uncertainty)},
          {un::kBandLow, number_or_null(u.band_low)},
          {un::kBandHigh, number_or_null(u.band_high)},
          {un::kCoarserOrder, number_or_null(u.coarser_order)}};
}

double CostLaw::at(double h) const { return scale * std::pow(h, -exponent); }

// Least squares of ln t = ln a − k ln h.
std::optional<CostLaw> fit_cost_law(const std::vector<double>& h, const std::vector<double>& t) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!(h[k] > 0.0) || !(t[k] > 0.0)) continue;
    const double x = std::log(h[k]), y = std::log(t[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++n;
  }
  const double denominator = n * sxx - sx * sx;
  if (n < 2 || !(std::abs(denominator) > 1e-300)) return std::nullopt;
  const double slope = (n * sxy - sx * sy) / denominator;
  return CostLaw{.exponent = -slope, .scale = std::exp((sy - slope * sx) / n)};
}

void fit_variant(json& variant) {
  std::map<std::string, std::vector<std::pair<std::size_t, double>>> values;  // run → value
  std::map<std::string, std::optional<double>> exact;
  auto& runs = variant[variant_keys::kRuns];
  std::vector<double> dx_done, seconds;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!completed(runs[k])) continue;
    // The cost law counts the runs the study timed (a carried-in run's time is null).
    if (runs[k][summary::kWallSeconds].is_number()) {
      dx_done.push_back(runs[k][run_keys::kDx].get<double>());
      seconds.push_back(runs[k][summary::kWallSeconds].get<double>());
    }
    for (const auto& [name, q] : runs[k][run_keys::kQuantities].items()) {
      values[name].push_back({k, q[qoi_keys::kValue].get<double>()});
      exact[name] =
          q[qoi_keys::kExact].is_null() ? std::nullopt : std::optional<double>(q[qoi_keys::kExact]);
    }
  }
  const auto law = fit_cost_law(dx_done, seconds);
  variant[study::kCost] =
      law ? json{{study::cost::kExponent, law->exponent}, {study::cost::kScale, law->scale}}
          : json(nullptr);
  json orders = json::object();
  for (const auto& [name, list] : values) {
    std::vector<double> dx, v;
    for (const auto& [k, value] : list) {
      dx.push_back(runs[k][run_keys::kDx].get<double>());
      v.push_back(value);
    }
    ConvergenceFit fit;
    if (exact[name]) {
      std::vector<double> errors;
      for (double x : v) errors.push_back(std::abs(x - *exact[name]));
      fit = fit_against_exact(dx, errors, *exact[name]);
    } else {
      fit = fit_richardson(dx, v);
    }
    for (std::size_t m = 0; m < list.size(); ++m) {
      runs[list[m].first][run_keys::kQuantities][name][qoi_keys::kError] =
          number_or_null(fit.errors[m]);
    }
    json entry = fit_to_json(fit);
    const DiscretisationUncertainty u = discretisation_uncertainty(dx, v);
    entry[study::fit::kUncertainty] = to_json(u);
    entry[study::fit::kNextHalving] = next_halving(u, law, u.spacings.front());
    orders[name] = entry;
  }
  variant[study::kConvergence] = orders;
}

json fit_time_step(const json& manifest) {
  // The runs at the finest dx of the baseline and of each variant that sets time.cfl alone.
  const auto& variants = manifest[study::kVariants];
  if (variants.empty()) return nullptr;
  double finest = INFINITY;
  // The study's own runs: a carried-in run (--reference-run) has no variant beside it.
  const auto own = [](const json& run) { return !run.contains(run_keys::kReference); };
  for (const auto& run : variants[0][variant_keys::kRuns])
    if (own(run)) finest = std::min(finest, run[run_keys::kDx].get<double>());
  std::vector<const json*> at_finest;
  for (const auto& variant : variants) {
    const auto& overrides = variant[variant_keys::kOverrides];
    const bool sets_courant_alone =
        overrides.size() == 1 && overrides[0].get<std::string>().rfind("time.cfl=", 0) == 0;
    if (variant[variant_keys::kName] != variant_keys::kBaseline && !sets_courant_alone) continue;
    for (const auto& run : variant[variant_keys::kRuns]) {
      if (own(run) && run[run_keys::kDx].get<double>() == finest && completed(run))
        at_finest.push_back(&run);
    }
  }
  std::vector<double> courant, seconds;
  for (const json* run : at_finest) {
    const double c = (*run)[summary::kCfl].get<double>();
    if (std::find(courant.begin(), courant.end(), c) != courant.end()) return nullptr;
    courant.push_back(c);
    seconds.push_back((*run)[summary::kWallSeconds].get<double>());
  }
  if (courant.size() < 3) return nullptr;
  const auto law = fit_cost_law(courant, seconds);
  json quantities = json::object();
  for (const auto& [name, q] : (*at_finest[0])[run_keys::kQuantities].items()) {
    std::vector<double> c, v;
    for (const json* run : at_finest) {
      if (!(*run)[run_keys::kQuantities].contains(name)) continue;
      c.push_back((*run)[summary::kCfl].get<double>());
      v.push_back((*run)[run_keys::kQuantities][name][qoi_keys::kValue].get<double>());
    }
    const DiscretisationUncertainty u = discretisation_uncertainty(c, v);
    quantities[name] = {{study::fit::kUncertainty, to_json(u)},
                        {study::fit::kNextHalving, next_halving(u, law, u.spacings.front())}};
  }
  std::vector<double> sorted = courant;
  std::sort(sorted.begin(), sorted.end());
  return {{study::time_step::kDx, finest},
          {study::time_step::kCourant, sorted},
          {study::kCost,
           law ? json{{study::cost::kExponent, law->exponent}, {study::cost::kScale, law->scale}}
               : json(nullptr)},
          {study::time_step::kQuantities, quantities}};
}

}  // namespace sphwall
