// wave_report's scaling section: speeds and moduli against a numeric swept value (report_sections.h).
#include <cmath>
#include <cstdlib>
#include <map>
#include <tuple>

#include "analysis/power_law_fit.h"
#include "apps/report_sections.h"

namespace report {
namespace an = gw::analysis;
using nlohmann::json;

namespace {

/// The number a swept value spells, or NaN.
double number_of(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && end != text.c_str() ? v : NAN;
}

/// One curve against the swept value, with its power law.
json curve(const std::string& label, const std::string& quantity, const std::vector<double>& x,
           const std::vector<double>& y, const std::vector<double>& err) {
  const an::PowerLawFit fit = an::fit_power_law(x, y);
  const auto finite_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(); };
  json e = json::array();
  for (double v : err) e.push_back(finite_or_null(v));
  return {{"label", label}, {"quantity", quantity}, {"x", x}, {"y", y}, {"error", e},
          {"exponent", fit.exponent}, {"exponent_error", finite_or_null(fit.exponent_error)},
          {"prefactor", std::exp(fit.log_prefactor)}, {"rms_log_residual", finite_or_null(fit.rms_log_residual)}};
}

}  // namespace

json scaling_section(const std::string& key, const std::vector<SweepRun>& runs) {
  // (wave, method) -> samples (x, v, σ_v, ρ)
  std::map<std::pair<std::string, std::string>, std::vector<std::tuple<double, double, double, double>>> by;
  for (const SweepRun& run : runs) {
    const double x = number_of(run.value);
    if (!(x > 0) || !std::isfinite(x)) return json();
    for (const an::SpeedRow& r : run.rows)
      if (std::isfinite(r.speed) && r.speed > 0) by[{r.wave, r.method}].emplace_back(x, r.speed, r.uncertainty, run.rho_bulk);
  }
  json speeds = json::array(), moduli = json::array();
  for (const auto& [id, samples] : by) {
    if (samples.size() < 2) continue;
    const auto& [wave, method] = id;
    std::vector<double> x, v, dv, m, dm;
    bool with_rho = true;
    for (const auto& [xi, vi, ei, rho] : samples) {
      x.push_back(xi), v.push_back(vi), dv.push_back(ei);
      with_rho &= rho > 0;
      m.push_back(rho * vi * vi), dm.push_back(2 * rho * vi * ei);  // ρ v², its error from σ_v
    }
    bool distinct = false;
    for (double xi : x) distinct |= xi != x.front();
    if (!distinct) continue;
    speeds.push_back(curve(wave + " (" + method + ")", "speed [m/s]", x, v, dv));
    if (with_rho && (wave == "P" || wave == "S"))
      moduli.push_back(curve((wave == "P" ? "M = rho v_P^2" : "G = rho v_S^2") + std::string(" (") + method + ")",
                             "modulus [Pa]", x, m, dm));
  }
  if (speeds.empty()) return json();
  return {{"key", key}, {"speeds", speeds}, {"moduli", moduli}};
}

}  // namespace report
