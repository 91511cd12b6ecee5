#pragma once
/// \file contact_params.h
/// Contact parameters of one material pair, built in one place from physical inputs (design.md §3),
/// and the seed's closed-form contact time and restitution (Mouraille & Luding, §2.1).
#include <cmath>

namespace gw::dem {

/// What the normal dashpot may do when k δ + γ_n δ̇ < 0 at the end of a separating collision.
enum class DashpotTension {
  kAllow,  ///< keep f_n = k δ + γ_n δ̇ (the seed's law; t_c and r are exactly the closed forms below)
  kClip,   ///< f_n = max(0, k δ + γ_n δ̇): never attractive (Schwager & Pöschel 2007 discuss the change in r)
};

/// Which contact law acts (contact_law.h): one per scene, picked at the force kernels' dispatch point.
enum class ContactLawKind {
  kLinear,        ///< linear spring–dashpot normal law, Cundall–Strack tangential spring (seed §2.1)
  kHertzMindlin,  ///< Hertz normal force, Mindlin's no-slip tangential stiffness (HertzMindlinLaw)
};

/// The Hertz–Mindlin law's material constants, for grains (and walls) of one elastic material.
struct HertzMindlinParams {
  double e_star = 0;   ///< E* = E / (2 (1 − ν²)) of two identical grains (Johnson 1985, §4.2) [Pa]
  double g_star = 0;   ///< G* = G / (2 (2 − ν)), G = E / (2 (1 + ν)) (Johnson 1985, §7.2) [Pa]
  double damping = 0;  ///< c of the dashpots γ = c sqrt(m* k) (HertzMindlinLaw) [1]
  double density = 0;  ///< grain density, for the pair's reduced mass m* [kg/m³]
  double reference_overlap = 0;  ///< the overlap k_n, γ_n, k_t, γ_t of ContactParams are taken at [m]
};

/// Linear spring–dashpot normal law and Cundall–Strack tangential law parameters. For the Hertz–Mindlin
/// law k_n, gamma_n, k_t and gamma_t hold the law's linearization at the scene's reference overlap (the
/// stiffest static contact): what the time step, t_c and r are derived from.
struct ContactParams {
  double k_n = 0;       ///< normal spring [N/m]
  double gamma_n = 0;   ///< normal dashpot [kg/s]
  double k_t = 0;       ///< tangential spring [N/m]
  double gamma_t = 0;   ///< tangential dashpot [kg/s]
  double mu = 0;        ///< Coulomb friction coefficient [1]
  DashpotTension tension = DashpotTension::kAllow;
  ContactLawKind law = ContactLawKind::kLinear;
  HertzMindlinParams hm;  ///< used with ContactLawKind::kHertzMindlin

  bool hertz_mindlin() const { return law == ContactLawKind::kHertzMindlin; }
  /// A scene needs the tangential law (springs, history, rotations) only if friction can act.
  bool frictional() const { return mu > 0 && k_t > 0; }
};

/// η0 = γ_n / (2 m_ij) [1/s] (seed §2.1).
inline double damping_rate(double gamma_n, double m_ij) { return gamma_n / (2.0 * m_ij); }

/// ω = sqrt(k/m_ij − η0²) [rad/s], the damped contact eigenfrequency (seed §2.1); NaN if overdamped.
inline double contact_frequency(double k_n, double gamma_n, double m_ij) {
  const double eta = damping_rate(gamma_n, m_ij);
  return std::sqrt(k_n / m_ij - eta * eta);
}

/// t_c = π/ω [s] (seed §2.1).
inline double contact_time(double k_n, double gamma_n, double m_ij) {
  return M_PI / contact_frequency(k_n, gamma_n, m_ij);
}

/// r = exp(−η0 t_c) [1] (seed §2.1).
inline double restitution(double k_n, double gamma_n, double m_ij) {
  return std::exp(-damping_rate(gamma_n, m_ij) * contact_time(k_n, gamma_n, m_ij));
}

/// Inverts the two relations above: k and γ_n from (t_c, r) for reduced mass m_ij:
/// η0 = −ln r / t_c, ω = π / t_c, k = m_ij (ω² + η0²), γ_n = 2 m_ij η0.
inline void stiffness_from_time(double t_c, double r, double m_ij, double* k_n, double* gamma_n) {
  const double eta = -std::log(r) / t_c;
  const double omega = M_PI / t_c;
  *k_n = m_ij * (omega * omega + eta * eta);
  *gamma_n = 2.0 * m_ij * eta;
}

}  // namespace gw::dem
