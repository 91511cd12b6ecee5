#include "analysis/dispersion.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include <Eigen/Dense>

#include "common/errors.h"

namespace gw::analysis {
namespace {

using Complex = std::complex<double>;

std::size_t next_power_of_two(std::size_t n) {
  std::size_t m = 1;
  while (m < n) m <<= 1;
  return m;
}

/// Column i of a layer-signal matrix as a time series of layer l.
std::vector<double> layer_series(const LayerSignals& s, std::size_t l) {
  std::vector<double> x(s.n_t);
  for (std::size_t i = 0; i < s.n_t; ++i) x[i] = s.at(i, l);
  return x;
}

/// Nonlinear least squares of the joint damped-sinusoid model by variable projection (header).
/// Parameters are scaled by the record length T: p = (ω_c T, γ_c T), τ = t / T ∈ [0, 1).
class SinusoidProblem {
public:
  SinusoidProblem(const std::vector<std::vector<double>>& series, bool offset) : offset_(offset) {
    n_t_ = static_cast<Eigen::Index>(series.front().size());
    x_.resize(n_t_, static_cast<Eigen::Index>(series.size()));
    for (std::size_t s = 0; s < series.size(); ++s)
      for (Eigen::Index i = 0; i < n_t_; ++i) x_(i, static_cast<Eigen::Index>(s)) = series[s][static_cast<std::size_t>(i)];
  }

  /// Basis columns [1], e^{−γτ} cos(ωτ), e^{−γτ} sin(ωτ) per component.
  Eigen::MatrixXd basis(const Eigen::VectorXd& p) const {
    const Eigen::Index n_c = p.size() / 2, off = offset_ ? 1 : 0;
    Eigen::MatrixXd phi(n_t_, off + 2 * n_c);
    for (Eigen::Index i = 0; i < n_t_; ++i) {
      const double tau = static_cast<double>(i) / static_cast<double>(n_t_);
      if (offset_) phi(i, 0) = 1.0;
      for (Eigen::Index c = 0; c < n_c; ++c) {
        const double env = std::exp(-p[2 * c + 1] * tau);
        phi(i, off + 2 * c) = env * std::cos(p[2 * c] * tau);
        phi(i, off + 2 * c + 1) = env * std::sin(p[2 * c] * tau);
      }
    }
    return phi;
  }

  /// Linear coefficients (least squares) for the nonlinear parameters p.
  Eigen::MatrixXd coefficients(const Eigen::VectorXd& p) const { return basis(p).colPivHouseholderQr().solve(x_); }

  /// The residual x − Φ(p) c(p), all series stacked.
  Eigen::VectorXd residual(const Eigen::VectorXd& p) const {
    const Eigen::MatrixXd phi = basis(p);
    const Eigen::MatrixXd r = x_ - phi * phi.colPivHouseholderQr().solve(x_);
    return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
  }

  const Eigen::MatrixXd& data() const { return x_; }

private:
  Eigen::MatrixXd x_;
  Eigen::Index n_t_ = 0;
  bool offset_;
};

/// Levenberg–Marquardt (Marquardt 1963) on the projected residual, central-difference Jacobian.
int minimize(const SinusoidProblem& prob, Eigen::VectorXd& p, int max_iterations) {
  Eigen::VectorXd r = prob.residual(p);
  double cost = r.squaredNorm(), lambda = 1e-3;
  const double floor = 1e-28 * prob.data().squaredNorm();
  const double h = 1e-5;  // step in ωT, γT [rad]: central-difference error O(h²) ≈ 1e-10 relative
  int it = 0;
  for (; it < max_iterations && cost > floor; ++it) {
    Eigen::MatrixXd jac(r.size(), p.size());
    for (Eigen::Index q = 0; q < p.size(); ++q) {
      Eigen::VectorXd pp = p, pm = p;
      pp[q] += h;
      pm[q] -= h;
      jac.col(q) = (prob.residual(pp) - prob.residual(pm)) / (2 * h);
    }
    const Eigen::MatrixXd a = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool accepted = false;
    double step = 0, old_cost = cost;
    while (!accepted && lambda < 1e12) {
      Eigen::MatrixXd lhs = a;
      lhs.diagonal() += lambda * a.diagonal().cwiseMax(1e-30);
      const Eigen::VectorXd delta = lhs.ldlt().solve(-g);
      const Eigen::VectorXd trial = p + delta;
      const Eigen::VectorXd r_trial = prob.residual(trial);
      if (r_trial.squaredNorm() < cost) {
        p = trial;
        r = r_trial;
        cost = r.squaredNorm();
        step = delta.lpNorm<Eigen::Infinity>();
        lambda = std::max(lambda / 3, 1e-12);
        accepted = true;
      } else {
        lambda *= 4;
      }
    }
    if (!accepted || step < 1e-12 || old_cost - cost < 1e-15 * old_cost) break;
  }
  return it;
}

/// Initial frequencies: peaks of the summed Hann-windowed, 8×-padded power spectrum in the band,
/// largest first, at least 3 bins of 1/T apart (outside the Hann main lobe), above the threshold.
std::vector<double> spectral_peaks(const std::vector<std::vector<double>>& series, double dt,
                                   const SinusoidFitOptions& opt) {
  const std::size_t n_t = series.front().size(), m = 8 * next_power_of_two(n_t);
  const std::vector<double> w = window_weights(Window::kHann, n_t);
  std::vector<double> power(m / 2 + 1, 0.0);
  for (const std::vector<double>& x : series) {
    double mean = 0;
    for (double v : x) mean += v / static_cast<double>(n_t);
    std::vector<double> y(n_t);
    for (std::size_t i = 0; i < n_t; ++i) y[i] = w[i] * (x[i] - mean);
    const std::vector<Complex> spec = real_fft(y, m);
    for (std::size_t j = 0; j < power.size(); ++j) power[j] += std::norm(spec[j]);
  }
  const double d_omega = 2 * M_PI / (static_cast<double>(m) * dt);
  std::vector<std::pair<double, double>> peaks;  // (power, refined ω)
  for (std::size_t j = 1; j + 1 < power.size(); ++j) {
    const double omega = static_cast<double>(j) * d_omega;
    if (omega < opt.omega_min || omega > opt.omega_max) continue;
    if (!(power[j] > power[j - 1] && power[j] >= power[j + 1])) continue;
    const double lm = std::log(power[j - 1]), l0 = std::log(power[j]), lp = std::log(power[j + 1]);
    const double den = lm - 2 * l0 + lp;
    const double shift = den < 0 ? 0.5 * (lm - lp) / den : 0.0;  // parabola through the log powers
    peaks.emplace_back(power[j], (static_cast<double>(j) + shift) * d_omega);
  }
  std::sort(peaks.begin(), peaks.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  const double separation = 3 * 2 * M_PI / (static_cast<double>(n_t) * dt);
  std::vector<double> chosen;
  for (const auto& [pw, omega] : peaks) {
    if (static_cast<int>(chosen.size()) >= opt.n_components || pw < opt.min_relative_power * peaks.front().first) break;
    const double peak_omega = omega;  // a structured binding cannot be captured before C++20 (clang refuses it)
    const bool apart = std::all_of(chosen.begin(), chosen.end(), [&](double o) { return std::abs(o - peak_omega) >= separation; });
    if (apart) chosen.push_back(omega);
  }
  return chosen;
}

}  // namespace

void validate_layer_signals(const LayerSignals& s) {
  if (s.n_t < 4 || s.n_l < 2) throw InputError("", "layers", "need at least 4 samples and 2 layers");
  if (s.values.size() != s.n_t * s.n_l) throw InputError("", "layers", "values must hold n_t × n_l samples");
  if (!(s.dt > 0) || !(s.dz > 0)) throw InputError("", "layers", "dt and dz must be positive");
}

double KwMap::total_power() const {
  double sum = 0;
  for (double p : power) sum += p;
  return sum;
}

KwMap kw_map(const LayerSignals& s, const KwMapOptions& opt) {
  validate_layer_signals(s);
  const std::size_t m = opt.n_fft == 0 ? s.n_t : opt.n_fft;
  if (m < s.n_t) throw InputError("", "n_fft", "the transform length must be at least the number of samples");
  const std::vector<double> w = window_weights(opt.window, s.n_t);
  double w2 = 0;
  for (double v : w) w2 += v * v;
  const std::size_t n_w = m / 2 + 1;
  // X_l(ω_j) = Σ_i w_i s_il e^{−iω_j t_i}; Σ_i w_i s_il e^{+iω_j t_i} = conj(X_l(ω_j)) for real s
  std::vector<std::vector<Complex>> x(s.n_l);
  for (std::size_t l = 0; l < s.n_l; ++l) {
    std::vector<double> y = layer_series(s, l);
    double mean = 0;
    if (opt.remove_mean)
      for (double v : y) mean += v / static_cast<double>(s.n_t);
    for (std::size_t i = 0; i < s.n_t; ++i) y[i] = w[i] * (y[i] - mean);
    x[l] = real_fft(y, m);
  }
  KwMap map;
  map.dk = 2 * M_PI / s.period();
  map.domega = 2 * M_PI / (static_cast<double>(m) * s.dt);
  const long n_lo = -static_cast<long>(s.n_l / 2);
  for (std::size_t ik = 0; ik < s.n_l; ++ik) map.k.push_back(static_cast<double>(n_lo + static_cast<long>(ik)) * map.dk);
  for (std::size_t j = 0; j < n_w; ++j) map.omega.push_back(static_cast<double>(j) * map.domega);
  map.power.assign(s.n_l * n_w, 0.0);
  const double norm = static_cast<double>(s.n_l) * static_cast<double>(s.n_l) * static_cast<double>(m) * w2;
  for (std::size_t ik = 0; ik < s.n_l; ++ik) {
    std::vector<Complex> phase(s.n_l);  // e^{−i k z_l}
    for (std::size_t l = 0; l < s.n_l; ++l) phase[l] = std::polar(1.0, -map.k[ik] * (s.z0 + static_cast<double>(l) * s.dz));
    for (std::size_t j = 0; j < n_w; ++j) {
      Complex sum = 0;
      for (std::size_t l = 0; l < s.n_l; ++l) sum += phase[l] * std::conj(x[l][j]);
      const double one_sided = (j == 0 || (m % 2 == 0 && j == m / 2)) ? 1.0 : 2.0;
      map.power[ik * n_w + j] = one_sided * std::norm(sum) / norm;
    }
  }
  return map;
}

std::vector<RidgePoint> extract_ridge(const KwMap& map, const RidgeOptions& opt) {
  std::vector<RidgePoint> ridge;
  const std::size_t n_w = map.omega.size();
  for (std::size_t ik = 0; ik < map.k.size(); ++ik) {
    const double k = map.k[ik];
    if (k < opt.k_min || k > opt.k_max) continue;
    double lo = opt.omega_min, hi = opt.omega_max;
    if (opt.guide) {
      const double g = opt.guide(k);
      lo = std::max(lo, g * (1 - opt.guide_halfwidth));
      hi = std::min(hi, g * (1 + opt.guide_halfwidth));
    }
    std::size_t best = n_w;
    for (std::size_t j = 0; j < n_w; ++j)
      if (map.omega[j] >= lo && map.omega[j] <= hi && (best == n_w || map.at(ik, j) > map.at(ik, best))) best = j;
    if (best == n_w || !(map.at(ik, best) > 0)) continue;
    RidgePoint pt{k, map.omega[best], map.at(ik, best)};
    if (best > 0 && best + 1 < n_w && map.at(ik, best - 1) > 0 && map.at(ik, best + 1) > 0) {
      const double lm = std::log(map.at(ik, best - 1)), l0 = std::log(pt.power), lp = std::log(map.at(ik, best + 1));
      const double den = lm - 2 * l0 + lp;
      if (den < 0) pt.omega += 0.5 * (lm - lp) / den * map.domega;  // vertex of the log-power parabola
    }
    ridge.push_back(pt);
  }
  return ridge;
}

SinusoidFit fit_damped_sinusoids(const std::vector<std::vector<double>>& series, double dt,
                                 const SinusoidFitOptions& opt) {
  if (series.empty() || series.front().size() < 8) throw InputError("", "series", "need at least 8 samples");
  for (const auto& x : series)
    if (x.size() != series.front().size()) throw InputError("", "series", "series of different lengths");
  if (!(dt > 0)) throw InputError("", "dt", "the sample spacing must be positive");
  if (opt.n_components < 1) throw InputError("", "n_components", "fit at least one sinusoid");
  const std::vector<double> start = spectral_peaks(series, dt, opt);
  if (start.empty()) throw NumericalError("fit_damped_sinusoids: no spectral peak in the band");
  const double t_rec = static_cast<double>(series.front().size()) * dt;  // T
  Eigen::VectorXd p(2 * static_cast<Eigen::Index>(start.size()));
  for (std::size_t c = 0; c < start.size(); ++c) {
    p[2 * static_cast<Eigen::Index>(c)] = start[c] * t_rec;
    p[2 * static_cast<Eigen::Index>(c) + 1] = 0.0;
  }
  const SinusoidProblem prob(series, opt.fit_offset);
  SinusoidFit fit;
  const Eigen::Index off = opt.fit_offset ? 1 : 0;
  std::vector<std::array<double, 3>> comps;  // (ω, γ, amplitude)
  for (;;) {
    fit.iterations += minimize(prob, p, opt.max_iterations);
    const Eigen::MatrixXd coef = prob.coefficients(p);
    comps.clear();
    for (Eigen::Index c = 0; c < p.size() / 2; ++c) {
      const double amp = std::sqrt(coef.row(off + 2 * c).squaredNorm() + coef.row(off + 2 * c + 1).squaredNorm());
      comps.push_back({std::abs(p[2 * c]) / t_rec, p[2 * c + 1] / t_rec, amp});
    }
    // A spectral side lobe taken for a peak fits with a negligible amplitude: drop the weakest such
    // component and refit the others from where they are.
    const auto weakest = std::min_element(comps.begin(), comps.end(), [](const auto& x, const auto& y) { return x[2] < y[2]; });
    const auto strongest = std::max_element(comps.begin(), comps.end(), [](const auto& x, const auto& y) { return x[2] < y[2]; });
    if (comps.size() == 1 || (*weakest)[2] * (*weakest)[2] >= opt.min_relative_power * (*strongest)[2] * (*strongest)[2]) break;
    const Eigen::Index drop = 2 * static_cast<Eigen::Index>(weakest - comps.begin());
    Eigen::VectorXd kept(p.size() - 2);
    kept << p.head(drop), p.tail(p.size() - drop - 2);
    p = kept;
  }
  std::sort(comps.begin(), comps.end());
  for (const auto& c : comps) {
    fit.omega.push_back(c[0]);
    fit.gamma.push_back(c[1]);
    fit.amplitude.push_back(c[2]);
  }
  const Eigen::MatrixXd centred = prob.data().rowwise() - prob.data().colwise().mean();
  const double scale = centred.norm();
  fit.relative_residual = scale > 0 ? prob.residual(p).norm() / scale : 0.0;
  return fit;
}

std::vector<ModeFit> fit_modes(const LayerSignals& s, const std::vector<int>& modes, const SinusoidFitOptions& opt) {
  validate_layer_signals(s);
  std::vector<ModeFit> out;
  for (int n : modes) {
    if (n < 1 || 2 * static_cast<std::size_t>(n) > s.n_l)
      throw InputError("", "modes", "mode " + std::to_string(n) + " outside 1 .. n_l/2");
    ModeFit mf;
    mf.n = n;
    mf.k = 2 * M_PI * n / s.period();  // k_n = 2πn/L
    std::vector<std::vector<double>> ab(2, std::vector<double>(s.n_t, 0.0));
    for (std::size_t l = 0; l < s.n_l; ++l) {
      const double z = s.z0 + static_cast<double>(l) * s.dz;
      const double c = 2 * std::cos(mf.k * z) / static_cast<double>(s.n_l), sn = 2 * std::sin(mf.k * z) / static_cast<double>(s.n_l);
      for (std::size_t i = 0; i < s.n_t; ++i) {
        ab[0][i] += c * s.at(i, l);
        ab[1][i] += sn * s.at(i, l);
      }
    }
    mf.fit = fit_damped_sinusoids(ab, s.dt, opt);
    out.push_back(std::move(mf));
  }
  return out;
}

std::vector<double> phase_velocity(const std::vector<double>& k, const std::vector<double>& omega) {
  if (k.size() != omega.size()) throw InputError("", "k", "k and omega differ in length");
  std::vector<double> v(k.size());
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i] == 0) throw InputError("", "k", "phase velocity at k = 0");
    v[i] = omega[i] / k[i];
  }
  return v;
}

std::vector<double> group_velocity(const std::vector<double>& k, const std::vector<double>& f) {
  const std::size_t n = k.size();
  if (n < 2 || f.size() != n) throw InputError("", "k", "group velocity needs ≥ 2 points of equal length");
  for (std::size_t i = 1; i < n; ++i)
    if (!(k[i] > k[i - 1])) throw InputError("", "k", "the k grid must be strictly increasing");
  if (n == 2) return std::vector<double>(2, (f[1] - f[0]) / (k[1] - k[0]));
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {  // Lagrange three-point derivative on a non-uniform grid
    const std::size_t c = std::min(std::max<std::size_t>(i, 1), n - 2);  // centre of the stencil
    const double x0 = k[c - 1], x1 = k[c], x2 = k[c + 1], x = k[i];
    v[i] = f[c - 1] * (2 * x - x1 - x2) / ((x0 - x1) * (x0 - x2)) + f[c] * (2 * x - x0 - x2) / ((x1 - x0) * (x1 - x2)) +
           f[c + 1] * (2 * x - x0 - x1) / ((x2 - x0) * (x2 - x1));
  }
  return v;
}

}  // namespace gw::analysis
