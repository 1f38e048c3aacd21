#include "app/check_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "contract/summary_keys.hpp"

namespace sphwall {

namespace {

namespace d = contract::summary::design;
namespace el = contract::summary::design::elastic;
namespace sk = contract::summary::seismic;

std::string value(const nlohmann::json& object, const char* key, double scale = 1.0,
                  const char* format = "{:.4g}") {
  if (!object.contains(key)) return "–";
  const nlohmann::json& v = object[key];
  if (v.is_number()) return fmt::format(fmt::runtime(format), scale * v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return v.get<std::string>();
  return "–";
}

// Rows of (label, value, unit) as a two-column table with aligned values.
std::string table(const std::string& title,
                  const std::vector<std::array<std::string, 3>>& rows) {
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r[0].size());
  std::string out = title + "\n";
  for (const auto& r : rows) {
    const std::string unit = r[1] == "–" ? "" : r[2];
    out += fmt::format("  {:<{}}  {:>12} {}\n", r[0], width, r[1], unit);
  }
  return out;
}

std::string verdict(const nlohmann::json& c, const char* factor, const char* minimum) {
  if (!c.contains(factor) || !c[factor].is_number()) return value(c, factor);
  const double f = c[factor].get<double>();
  const double m = c.contains(minimum) && c[minimum].is_number() ? c[minimum].get<double>() : 1.0;
  return fmt::format("{:.3f} ({} {:.2f})", f, f >= m ? "passes" : "FAILS", m);
}

}  // namespace

std::string checks_as_text(const nlohmann::json& c, std::size_t index) {
  std::string out = fmt::format("Wall {}: design checks at the design g = {} m/s²\n", index + 1,
                                value(c, d::kDesignGravity));
  if (value(c, d::kStatus) != d::status::kComputed) {
    out += "  not computed:\n";
    for (const auto& m : c.value(d::kMessages, nlohmann::json::array())) {
      out += "  - " + m.get<std::string>() + "\n";
    }
    return out;
  }
  out += table("Under the active thrust (trial wedge)",
               {{"horizontal thrust E_h", value(c, d::kActiveForceHorizontal, 1e-3), "kN/m"},
                {"sliding F_s", verdict(c, d::kSlidingFactor, d::kSlidingMinimum), ""},
                {"sliding resistance R_s, through the " + value(c, d::kSlidingThrough),
                 value(c, d::kSlidingResistance, 1e-3), "kN/m"},
                {"overturning F_t", verdict(c, d::kOverturningFactor, d::kOverturningMinimum), ""},
                {"resultant in the middle third", value(c, d::kMiddleThirdPass), ""},
                {"toe pressure", value(c, d::kToePressure, 1e-3), "kPa"},
                {"slope F (Bishop, planes)", value(c, d::kSlopeFactor), ""}});
  out += table("Under the at-rest thrust (column estimate, K0)",
               {{"horizontal thrust E_h0", value(c, d::kAtRestForceHorizontal, 1e-3), "kN/m"},
                {"sliding F_s0", value(c, d::kAtRestSlidingFactor), ""},
                {"overturning F_t0", value(c, d::kAtRestOverturningFactor), ""}});
  if (c.contains(d::kElasticAtRest)) {
    const auto& e = c[d::kElasticAtRest];
    std::vector<std::array<std::string, 3>> rows;
    for (const auto* kind : {el::kFrictional, el::kRough, el::kSmooth}) {
      if (!e.contains(kind)) continue;
      const auto& part = e[kind];
      rows.push_back({std::string(kind) + ": E_h", value(part, el::kHorizontal, 1e-3), "kN/m"});
      rows.push_back({std::string(kind) + ": F_s0, F_t0",
                      value(part, el::kSliding, 1.0, "{:.3f}") + ", " +
                          value(part, el::kOverturning, 1.0, "{:.3f}"),
                      ""});
    }
    out += table("Under the at-rest thrust of the elastic ground as built (method §22b)", rows);
  }
  if (c.contains(d::kBearing)) {
    namespace bk = d::bearing;
    const auto& b = c[d::kBearing];
    if (!b.value(bk::kApplies, false)) {
      out += "Bearing resistance (method §22c)\n  " + b.value(bk::kNote, std::string()) + "\n";
    } else {
      out += table("Bearing resistance (EN 1997-1 Annex D, method §22c)",
                   {{"foundation φ', c'", value(b, bk::kFrictionAngle) + "°, " +
                                              value(b, bk::kCohesion, 1e-3) + " kPa", ""},
                    {"effective width B'", value(b, bk::kEffectiveWidth), "m"},
                    {"resistance R", value(b, bk::kResistance, 1e-3), "kN/m"},
                    {"R/V under the active thrust", value(b, bk::kFactor), ""},
                    {"R/V under the at-rest thrust", value(b, bk::kAtRestFactor), ""}});
    }
  }
  if (c.contains(contract::summary::kSeismic)) {
    const auto& s = c[contract::summary::kSeismic];
    std::vector<std::array<std::string, 3>> rows = {
        {"g when the motion starts", value(s, sk::kGravity), "m/s²"},
        {"k_h, k_v", value(s, sk::kHorizontalCoefficient) + ", " + value(s, sk::kVerticalCoefficient), ""},
        {"K_AE (trial wedge)", value(s, sk::kThrustCoefficient), ""},
        {"K_AE (Mononobe–Okabe)", value(s, sk::kMononobeOkabe), ""},
        {"F_s, F_t under k_h", value(s, sk::kSlidingFactor) + ", " + value(s, sk::kOverturningFactor), ""},
        {"k_y under the active thrust", value(s, sk::kYieldCoefficient), ""},
        {"Newmark's displacement", value(s, sk::kNewmark, 1e3), "mm"},
        {"Richards–Elms", value(s, sk::kRichardsElms, 1e3), "mm"}};
    if (s.contains(sk::kUnderAtRestThrust)) {
      const auto& r = s[sk::kUnderAtRestThrust];
      rows.push_back({"k_y under the at-rest thrust", value(r, sk::kYieldCoefficient), ""});
      rows.push_back({"  its Newmark displacement", value(r, sk::kNewmark, 1e3), "mm"});
    }
    out += table("Seismic checks (method §28, §28b)", rows);
  }
  return out;
}

}  // namespace sphwall
