#include "app/study_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_command.hpp"
#include "app/study_ensemble.hpp"
#include "app/study_reference_runs.hpp"
#include "app/study_runs.hpp"
#include "contract/study_manifest_keys.hpp"
#include "core/atomic_file.hpp"
#include "report/study_plots.hpp"
#include "studies/study_convergence.hpp"
#include "studies/study_run_entry.hpp"

namespace sphwall {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;
namespace qoi_keys = contract::study::variant::run::quantity;

namespace {

using nlohmann::json;
namespace summary = contract::summary;

struct Variant {
  std::string name;                    // "baseline" (variant_keys::kBaseline) or "key=value"
  std::vector<std::string> overrides;  // --set of this variant
  std::string argument;                // the option it comes from: "--vary cfl=0.2,0.3"
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) parts.push_back(item);
  return parts;
}

std::string full_key(const std::string& key) {
  if (key == "h_over_dx" || key == "kernel") return "sph." + key;
  if (key == "cfl") return "time." + key;
  return key;
}

// "h_over_dx=1.2,1.5,cfl=0.1": a comma-separated item with '=' starts a new key.
bool parse_vary(const std::string& text, std::vector<Variant>& out, std::string& error) {
  std::string key;
  for (const std::string& item : split(text, ',')) {
    std::string value = item;
    if (const auto eq = item.find('='); eq != std::string::npos) {
      key = item.substr(0, eq);
      value = item.substr(eq + 1);
    }
    if (key.empty() || value.empty()) {
      error = fmt::format("--vary '{}': write key=value[,value...], e.g. --vary h_over_dx=1.2,1.5",
                          text);
      return false;
    }
    out.push_back({key + "=" + value, {full_key(key) + "=" + value}, "--vary " + text});
  }
  return true;
}

std::string dx_folder(double dx) { return fmt::format("dx_{:.6g}", dx); }

std::string folder_name(const std::string& variant) {
  std::string name;
  for (char c : variant)
    name += (std::isalnum(static_cast<unsigned char>(c)) || c == '.') ? c : '_';
  return name;
}

json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return json::parse(in, nullptr, false);
}

void write_csv(const json& study, const std::filesystem::path& file) {
  std::string csv =
      "variant,dx,h_over_dx,cfl,kernel,particles,steps,wall_seconds,particle_steps_per_second,"
      "status,quantity,value,error,observed_order,order_method\n";
  auto num = [](const json& j) {
    return j.is_number() ? fmt::format("{:.9g}", j.get<double>()) : "";
  };
  for (const auto& variant : study[contract::study::kVariants]) {
    for (const auto& run : variant[variant_keys::kRuns]) {
      const std::string head = fmt::format(
          "{},{},{},{},{},{},{},{},{},{}", variant[variant_keys::kName].get<std::string>(),
          num(run[run_keys::kDx]), num(run[summary::kHOverDx]), num(run[summary::kCfl]),
          run[summary::kKernel].get<std::string>(), run[run_keys::kParticles].get<std::size_t>(),
          run[summary::kSteps].get<std::size_t>(), num(run[summary::kWallSeconds]),
          num(run[summary::kParticleStepsPerSecond]), run[summary::kStatus].get<std::string>());
      for (const auto& [name, q] : run[run_keys::kQuantities].items()) {
        const auto& c = variant[contract::study::kConvergence][name];
        csv += fmt::format("{},{},{},{},{},{}\n", head, name, num(q[qoi_keys::kValue]),
                           num(q[qoi_keys::kError]), num(c[contract::study::fit::kOrder]),
                           c[contract::study::fit::kMethod].get<std::string>());
      }
    }
  }
  write_text_atomically(file, csv);
}

// The run of one variant at one spacing: STUDY/runs/VARIANT/dx_DX.
StudyRun refinement_run(const StudyOptions& o, const Variant& variant, double dx) {
  StudyRun run{.folder = (std::filesystem::path(contract::kStudyRunsFolder) /
                          folder_name(variant.name) / dx_folder(dx))
                             .generic_string(),
               .overrides = o.overrides,
               .label = fmt::format("{} dx = {:g} m", variant.name, dx),
               .argument = variant.argument};
  for (const auto& s : variant.overrides) run.overrides.push_back(s);
  run.overrides.push_back(fmt::format("sph.dx={:.17g}", dx));
  return run;
}

// The spacings of --refine, coarse to fine, or an error message.
bool parse_refine(const std::string& refine, std::vector<double>& spacings, std::string& error) {
  for (const std::string& item : split(refine, ',')) {
    char* end = nullptr;
    const double dx = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(dx > 0.0) || !std::isfinite(dx)) {
      error = fmt::format(
          "--refine '{}': '{}' is not a positive spacing in metres; write e.g. "
          "--refine 0.05,0.025,0.0125",
          refine, item);
      return false;
    }
    if (!spacings.empty() && !(dx < spacings.back())) {
      error = fmt::format(
          "--refine '{}': {} does not fall below {}; give the spacings coarse to fine, each "
          "smaller than the one before, e.g. --refine 0.05,0.025,0.0125",
          refine, item, fmt::format("{:g}", spacings.back()));
      return false;
    }
    spacings.push_back(dx);
  }
  if (spacings.size() < 2) {
    error = fmt::format(
        "--refine '{}': give two spacings or more (a discretisation uncertainty needs three), "
        "e.g. --refine 0.05,0.025,0.0125",
        refine);
    return false;
  }
  return true;
}

// Each refinement run's summary.json gains the study's uncertainty of every quantity.
void mark_run_summaries(const StudyOptions& o, const json& study) {
  namespace s = contract::study;
  for (const auto& variant : study[s::kVariants]) {
    for (const auto& run : variant[variant_keys::kRuns]) {
      if (run.contains(run_keys::kReference)) continue;  // not the study's folder to write
      const auto file = o.output / run[run_keys::kFolder].get<std::string>() / contract::kSummary;
      json summary = read_json(file);
      if (!summary.is_object()) continue;
      json quantities = json::object();
      for (const auto& [name, fit] : variant[s::kConvergence].items()) {
        quantities[name] = fit[s::fit::kUncertainty];
      }
      summary[s::kRunUncertainty] = {
          {s::kRunStudy, "../../../" + std::string(contract::kStudyManifest)},
          {s::kRunQuantities, quantities}};
      write_text_atomically(file, summary.dump(2) + "\n");
    }
  }
}

// One line of the terminal: the uncertainty of `name` over dx or C.
void print_uncertainty(const std::string& name, const json& u) {
  namespace un = contract::study::uncertainty;
  namespace kinds = un::kind;
  const std::string kind = u[un::kKind].get<std::string>();
  const auto num = [&](const char* key) { return u[key].is_number() ? u[key].get<double>() : NAN; };
  if (kind == kinds::kMonotone) {
    fmt::print("  {}: monotone, p = {:.3g}, extrapolated {:.6g}, U = {:.3g} (GCI {:.3g} %)\n", name,
               num(un::kObservedOrder), num(un::kExtrapolatedValue), num(un::kUncertainty),
               100.0 * num(un::kGciFine));
  } else if (kind == kinds::kOscillatory) {
    fmt::print("  {}: oscillatory, the band {:.6g} to {:.6g}, U = {:.3g}\n", name,
               num(un::kBandLow), num(un::kBandHigh), num(un::kUncertainty));
  } else if (kind == kinds::kDivergent) {
    fmt::print("  {}: divergent, no uncertainty (the values span {:.6g} to {:.6g})\n", name,
               num(un::kBandLow), num(un::kBandHigh));
  } else if (kind == kinds::kFinestAgree) {
    fmt::print("  {}: the two finest agree, the band {:.6g} to {:.6g}, U = {:.3g}\n", name,
               num(un::kBandLow), num(un::kBandHigh), num(un::kUncertainty));
  } else if (kind == kinds::kUnchanged) {
    fmt::print("  {}: unchanged over the three finest\n", name);
  } else {
    fmt::print("  {}: no uncertainty: it needs three resolutions, {} ran\n", name,
               u[un::kSpacings].size());
  }
}

// What --ensemble and --perturbation ask for, or an error message.
bool check_ensemble(const StudyOptions& o, std::string& error) {
  if (*o.ensemble < 2) {
    error = fmt::format(
        "--ensemble {}: give two runs or more (a spread needs two), e.g. "
        "--ensemble 5",
        *o.ensemble);
    return false;
  }
  if (!(o.perturbation > 0.0 && o.perturbation < 0.1)) {
    error = fmt::format(
        "--perturbation {:g}: give an amplitude relative to dx above 0 and below "
        "0.1, e.g. --perturbation 1e-9 (round-off sized)",
        o.perturbation);
    return false;
  }
  if (o.ensemble_dx && !(*o.ensemble_dx > 0.0 && std::isfinite(*o.ensemble_dx))) {
    error = fmt::format(
        "--ensemble-dx {:g}: give the ensemble's lattice spacing in metres, above 0, e.g. "
        "--ensemble-dx 0.2",
        *o.ensemble_dx);
    return false;
  }
  return true;
}

}  // namespace

int study_command(const StudyOptions& o) {
  std::vector<double> spacings;
  std::string error;
  if (o.refine.empty() && !o.ensemble) {
    error =
        "give --refine dx1,dx2,dx3 (a refinement), --ensemble N (the spread over N seeds) or "
        "both";
  } else if (!o.refine.empty()) {
    parse_refine(o.refine, spacings, error);
  }
  if (error.empty() && o.ensemble) check_ensemble(o, error);
  if (error.empty() && o.ensemble_dx && !o.ensemble) {
    error = "--ensemble-dx sets the ensemble's spacing: give --ensemble N with it";
  }
  if (error.empty() && spacings.empty() && !o.vary.empty()) {
    error = "--vary changes the refinement's settings: give --refine dx1,dx2,dx3 with it";
  }
  if (!error.empty()) {
    fmt::print(stderr, "error: {}\n", error);
    return kBadInput;
  }
  std::vector<Variant> variants;
  if (!spacings.empty()) variants.push_back({variant_keys::kBaseline, {}, "--refine " + o.refine});
  for (const std::string& text : o.vary) {
    std::string error;
    if (!parse_vary(text, variants, error)) {
      fmt::print(stderr, "error: {}\n", error);
      return kBadInput;
    }
  }

  std::vector<ReferenceRun> reference_runs;
  if (const int code = read_reference_runs(o, spacings, reference_runs); code != kOk) return code;

  // Every run first (the ensemble at --ensemble-dx, else the refinement's finest spacing, else
  // the scene's own), then the study from their summaries.
  std::vector<StudyRun> runs;
  for (const Variant& variant : variants) {
    for (double dx : spacings) runs.push_back(refinement_run(o, variant, dx));
  }
  std::optional<double> ensemble_dx = o.ensemble_dx;
  if (!ensemble_dx && !spacings.empty()) {
    ensemble_dx = *std::min_element(spacings.begin(), spacings.end());
  }
  if (o.ensemble) {
    for (StudyRun& r : ensemble_runs(o, ensemble_dx)) runs.push_back(std::move(r));
  }
  int jobs = 1;
  if (const int code = run_study_runs(o, runs, jobs); code != kOk) return code;

  json study = {{contract::study::kScene, o.scene.string()},
                {contract::study::kRefine, spacings},
                {contract::study::kOverrides, o.overrides},
                {contract::study::kJobs, jobs},
                {contract::study::kVariants, json::array()}};
  std::vector<std::string> quantity_order;  // as study_quantities lists them
  for (const Variant& variant : variants) {
    json v = {{variant_keys::kName, variant.name},
              {variant_keys::kOverrides, variant.overrides},
              {variant_keys::kRuns, json::array()}};
    for (double dx : spacings) {
      const std::string folder = refinement_run(o, variant, dx).folder;
      v[variant_keys::kRuns].push_back(study_run_entry(
          dx, folder, read_json(o.output / folder / contract::kSummary), quantity_order));
    }
    if (variant.name == variant_keys::kBaseline) {
      for (const ReferenceRun& r : reference_runs) {
        v[variant_keys::kRuns].push_back(reference_run_entry(r, quantity_order));
      }
    }
    fit_variant(v);
    study[contract::study::kVariants].push_back(v);
  }
  if (const json time_step = fit_time_step(study); !time_step.is_null()) {
    study[contract::study::kTimeStep] = time_step;
  }
  if (o.ensemble) {
    json block;
    collect_ensemble(o, ensemble_dx, block, quantity_order);
    study[contract::study::kEnsemble] = block;
  }
  // The quantity the plot and the summary lead with: the first one the case records.
  const std::string primary = quantity_order.empty() ? "" : quantity_order.front();
  study["primary_quantity"] = primary;
  study["quantities"] = quantity_order;

  std::filesystem::create_directories(o.output / contract::kPlotsFolder);
  // The figures first: study.json names those drawn (report/study_plots.hpp).
  study[contract::study::kPlots] = json::array();
  if (!primary.empty() && !variants.empty()) {
    study[contract::study::kPlots] =
        report::write_study_plots(study, primary, o.output / contract::kPlotsFolder);
  }
  write_text_atomically(o.output / contract::kStudyManifest, study.dump(2) + "\n");
  write_csv(study, o.output / contract::kStudyTable);
  mark_run_summaries(o, study);

  for (const auto& v : study[contract::study::kVariants]) {
    fmt::print("{}:\n  {:>10} {:>10} {:>10} {:>12} {:>12}\n",
               v[variant_keys::kName].get<std::string>(), "dx", "particles", "wall s", primary,
               "error");
    for (const auto& r : v[variant_keys::kRuns]) {
      const json q = r[run_keys::kQuantities].value(primary, json::object());
      if (r.contains(run_keys::kReference)) {
        namespace ref = run_keys::reference;
        const json& from = r[run_keys::kReference];
        fmt::print("  (carried in: {}, build {}{})\n", from[ref::kSource].get<std::string>(),
                   from[ref::kBuild].get<std::string>(),
                   from[ref::kSceneMatches].get<bool>()
                       ? ""
                       : "; not counted, its scene differs at " +
                             from[ref::kFirstDifference].get<std::string>());
      }
      fmt::print("  {:>10.4g} {:>10} {:>10.3g} {:>12.4g} {:>12.4g}\n",
                 r[run_keys::kDx].get<double>(), r[run_keys::kParticles].get<std::size_t>(),
                 r[summary::kWallSeconds].is_number() ? r[summary::kWallSeconds].get<double>()
                                                      : NAN,
                 q.value(qoi_keys::kValue, NAN),
                 q.contains(qoi_keys::kError) && q[qoi_keys::kError].is_number()
                     ? q[qoi_keys::kError].get<double>()
                     : NAN);
    }
    const json c = v[contract::study::kConvergence].value(primary, json::object());
    if (c.contains(contract::study::fit::kOrder) && c[contract::study::fit::kOrder].is_number()) {
      fmt::print("  observed order of {} ({}): {:.2f}\n", primary,
                 c[contract::study::fit::kMethod].get<std::string>(),
                 c[contract::study::fit::kOrder].get<double>());
    } else {
      fmt::print("  no observed order of {}: {}\n", primary,
                 c.value(contract::study::fit::kNote, "no runs"));
    }
    fmt::print("  discretisation uncertainty over dx (Celik et al. 2008):\n");
    for (const auto& name : quantity_order) {
      if (v[contract::study::kConvergence].contains(name)) {
        print_uncertainty(
            name, v[contract::study::kConvergence][name][contract::study::fit::kUncertainty]);
      }
    }
  }
  if (study.contains(contract::study::kTimeStep)) {
    fmt::print("discretisation uncertainty over the Courant number at dx = {:g} m:\n",
               study[contract::study::kTimeStep][contract::study::time_step::kDx].get<double>());
    for (const auto& [name, q] :
         study[contract::study::kTimeStep][contract::study::time_step::kQuantities].items()) {
      print_uncertainty(name, q[contract::study::fit::kUncertainty]);
    }
  }
  if (o.ensemble) print_ensemble(study[contract::study::kEnsemble], quantity_order);
  fmt::print(
      "study: {}\n",
      std::filesystem::absolute(o.output / contract::kStudyManifest).lexically_normal().string());
  return kOk;
}

}  // namespace sphwall
