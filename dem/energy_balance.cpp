#include "dem/energy_balance.h"

#include <algorithm>
#include <cmath>

namespace gw::dem {

EnergyBalance energy_balance(const RunRecord& r, double e_static) {
  EnergyBalance b;
  const std::size_t n = r.energy_time.size();
  if (n == 0) return b;
  auto total = [&](std::size_t k) { return r.kinetic[k] + r.rotational[k] + r.elastic_normal[k] + r.elastic_tangential[k]; };
  const double e0 = total(0);
  double w_max = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = r.dissipated_dashpot[k] + r.dissipated_sliding[k];
    b.residual.push_back(total(k) + d - r.wall_work[k] - e0);
    b.max_abs = std::max(b.max_abs, std::abs(b.residual.back()));
    w_max = std::max(w_max, std::abs(r.wall_work[k]));
  }
  b.input = std::max(0.0, e0 - e_static) + w_max;
  b.dissipated = r.dissipated_dashpot.back() + r.dissipated_sliding.back();
  b.final = b.residual.back();
  // Ordinary least squares slope of R against t.
  double t_mean = 0, r_mean = 0;
  for (std::size_t k = 0; k < n; ++k) t_mean += r.energy_time[k], r_mean += b.residual[k];
  t_mean /= double(n), r_mean /= double(n);
  double stt = 0, str = 0;
  for (std::size_t k = 0; k < n; ++k) {
    stt += (r.energy_time[k] - t_mean) * (r.energy_time[k] - t_mean);
    str += (r.energy_time[k] - t_mean) * (b.residual[k] - r_mean);
  }
  if (stt > 0) b.drift = str / stt * (r.energy_time.back() - r.energy_time.front());
  return b;
}

}  // namespace gw::dem
