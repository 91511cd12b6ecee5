#pragma once
/// \file hertz_restitution.h
/// The restitution coefficient of a head-on collision under the Hertz–Mindlin law's viscoelastic
/// dashpot (hertz_mindlin_law.h), and its inverse.
///
/// With F = (4/3) E* √R* δ^{3/2} + c √(m* k_n) δ̇, k_n = 2 E* √(R* δ), the collision m* δ̈ = −F scales
/// (δ = L X, t = L τ/v₀, L = (m* v₀² / ((4/3) E* √R*))^{2/5}) to
///   X'' = −X^{3/2} − c √(3/2) X^{1/4} X',   X(0) = 0, X'(0) = 1,
/// whose exit speed −X'(τ_end) at X(τ_end) = 0 is the restitution e(c): it depends on c alone, not on the
/// impact velocity, the masses or the moduli (Tsuji, Tanaka & Ishida 1992 found the same δ^{1/4} damping
/// constant-restitution). Undamped (c = 0) the contact lasts τ = 2 (5/4)^{2/5} ∫₀¹ (1 − x^{5/2})^{−1/2} dx
/// ≈ 3.2181, Hertz's t_c = 2.9432 δ_max / v₀ (Johnson 1985, §11.1). With DashpotTension::kClip the
/// contact ends where the force first vanishes.
namespace gw::dem {

/// e(c) by fourth-order Runge–Kutta on the scaled collision (step 1e-4: e to about 1e-7).
double hertz_restitution(double damping, bool clip_tension);

/// Smallest restitution hertz_damping() accepts: below it the contact takes beyond τ = 50 to end.
inline constexpr double kHertzMinRestitution = 0.1;

/// The c with e(c) = `restitution` in [kHertzMinRestitution, 1], by bisection (e falls with c).
double hertz_damping(double restitution, bool clip_tension);

}  // namespace gw::dem
