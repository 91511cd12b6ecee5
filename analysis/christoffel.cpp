#include "analysis/christoffel.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "common/errors.h"

namespace gw::analysis {

ChristoffelWaves christoffel(const Tensor4& c, double rho_bulk, const Eigen::Vector3d& direction) {
  if (!(direction.norm() > 0)) throw InputError("", "direction", "zero propagation direction");
  if (!(rho_bulk > 0)) throw InputError("", "rho_bulk", "bulk density must be positive");
  const Eigen::Vector3d n = direction.normalized();
  Eigen::Matrix3d gamma = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < 3; ++l) gamma(i, k) += c(i, j, k, l) * n[j] * n[l];  // Γ_ik = C_ijkl n_j n_l
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (gamma + gamma.transpose()));
  ChristoffelWaves out;
  out.direction = n;
  for (int w = 0; w < 3; ++w) {
    const int e = 2 - w;  // eigenvalues ascend; the fastest wave first
    Wave& wave = out.waves[static_cast<std::size_t>(w)];
    const double rho_v2 = es.eigenvalues()[e];
    wave.speed = rho_v2 > 0 ? std::sqrt(rho_v2 / rho_bulk) : 0.0;  // ρ v² = eigenvalue of Γ
    wave.polarization = es.eigenvectors().col(e);
    wave.longitudinality = std::abs(wave.polarization.dot(n));
  }
  return out;
}

std::vector<Eigen::Vector3d> quarter_sphere_directions(int n_theta, int n_phi) {
  std::vector<Eigen::Vector3d> dirs{Eigen::Vector3d::UnitZ()};
  for (int t = 1; t < n_theta; ++t) {
    const double theta = 0.5 * M_PI * t / (n_theta - 1);
    for (int p = 0; p < n_phi; ++p) {
      const double phi = n_phi > 1 ? 0.5 * M_PI * p / (n_phi - 1) : 0.0;
      dirs.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  return dirs;
}

std::vector<ChristoffelWaves> christoffel_table(const Tensor4& c, double rho_bulk,
                                                const std::vector<Eigen::Vector3d>& directions) {
  std::vector<ChristoffelWaves> out;
  out.reserve(directions.size());
  for (const auto& d : directions) out.push_back(christoffel(c, rho_bulk, d));
  return out;
}

}  // namespace gw::analysis
