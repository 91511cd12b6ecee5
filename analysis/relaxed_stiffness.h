#pragma once
/// \file relaxed_stiffness.h
/// The relaxed (non-affine) stiffness tensor: under a homogeneous strain ε the particles' 6 degrees of
/// freedom q (translation u_p and rotation θ_p) relax to the minimum of the contact energy.
///
/// Kinematics (linear, small strain). Contact c between i and j has one contact point on the line of
/// centres, at arms r_i = −α_i n and r_j = +α_j n from the centres, α = a − δ/2 (mid-overlap plane),
/// so that α_i + α_j = ℓ = |l|. The relative displacement at the contact point is
///   Δ_c = ε·l + B_c q,   B_c q = u_i − u_j + α_i n×θ_i + α_j n×θ_j,
/// which vanishes for any rigid motion (u = ω×x, θ = ω). The springs K_c = k_n n⊗n + k_t (δ − n⊗n)
/// (k_t = 0 when sliding or normal_only) store W = (1/2V) Σ_c Δ_cᵀ K_c Δ_c. With ε in Mandel
/// components e (ε·l = L_c e):
///   W = (1/2V) [eᵀ A e + 2 qᵀ Ξ e + qᵀ H q],  A = Σ L_cᵀK_cL_c,  Ξ = Σ B_cᵀK_cL_c,  H = Σ B_cᵀK_cB_c.
/// Minimizing over q gives H q = −Ξ e and
///   C_relaxed = C_affine − (1/V) Ξᵀ H⁺ Ξ                              (Lemaître & Maloney 2006, J. Stat. Phys. 123, 415)
/// H is positive semidefinite, so the correction Ξᵀ H⁺ Ξ is positive semidefinite and the affine tensor
/// is an upper bound. Ξ lies in the range of H (each term is B_cᵀ K_c^{1/2} times a matrix), so the
/// zero modes of H (rigid translations, rigid rotations of a non-periodic packing, floppy modes) do not
/// enter. Exact zero rows (rattlers without contacts, rotations without tangential stiffness) are removed
/// before solving. The prestress (geometric) stiffness f_n/ℓ of the loaded contacts is neglected, an
/// O(δ/ℓ) effect. Periodic packings need nothing special: l is the minimum-image branch and q is one
/// value per particle, so the fluctuation is periodic by construction.
///
/// For a slab the stress response is averaged over the slab with the contact weights w_c of
/// select_volume(): C = (A_w − Ξ_wᵀ H⁺ Ξ)/V, symmetrized (for the box, w = 1 and it is exact).
///
/// Wall contacts (walls of infinite mass that follow the affine strain, contact point on the wall plane
/// at arm a − δ) always enter H and Ξ with B_w q = u_p + (a − δ) n×θ_p; they enter A_w and Ξ_w with the
/// weights of select_volume() (1 for a `walls` volume, else 0). The walls pin the rigid translations
/// along their normals, so a walled packing relaxes non-trivially even when its interior is a lattice.
#include "analysis/fabric.h"
#include "analysis/stiffness_tensor.h"
#include "analysis/tensor4.h"

namespace gw::analysis {

/// Linear solver for H x = Ξ.
/// CG is the default: the simplicial LDLᵀ fill-in on a 3-D contact network is nearly dense (530 s on a
/// 6400-particle packing); timings of CG in docs/benchmarks.md ("Stiffness from fabric").
enum class RelaxSolver {
  kConjugateGradient,  ///< block-Jacobi (6×6 per particle) preconditioned CG on H, six columns in lock step
  kLdlt                ///< sparse LDLᵀ (Eigen SimplicialLDLT, AMD ordering) of H + η diag(H); small packings only
};

/// Options of relaxed_stiffness().
struct RelaxOptions {
  bool normal_only = false;               ///< drop the tangential springs
  RelaxSolver solver = RelaxSolver::kConjugateGradient;  ///< linear solver
  double regularization = 1e-12;          ///< η of kLdlt: relative diagonal shift that regularizes zero modes [1]
  double tolerance = 1e-12;               ///< kConjugateGradient: stop at ‖r_c‖ ≤ tolerance · s_c, s_c = √(Σ_contacts ‖Ξ_c col‖²) [1]
};

/// Affine and relaxed tensors and the solver diagnostics.
struct RelaxedStiffness {
  Tensor4 affine;            ///< C_affine from A/V (equals affine_stiffness().total) [Pa]
  Tensor4 relaxed;           ///< C_relaxed [Pa]
  Matrix6 correction;        ///< Mandel matrix of (1/V) Ξᵀ H⁺ Ξ (positive semidefinite for the box) [Pa]
  double volume = 0;         ///< averaging volume [m³]
  double rho_bulk = 0;       ///< Σ m / V [kg/m³]
  std::size_t n_dof = 0;     ///< degrees of freedom kept in H
  std::size_t n_rattlers = 0;  ///< particles without a stiff contact (all 6 DOFs removed)
  std::size_t n_dropped = 0;   ///< DOFs removed in total (zero rows of H)
  int iterations = 0;        ///< CG iterations (the six columns run in lock step; 0 for LDLᵀ)
  double residual = 0;       ///< largest ‖H x − Ξ_c‖/s_c over the 6 columns (s_c: see RelaxOptions::tolerance) [1]
};

/// Relaxed stiffness of `fabric` over `vol`. Throws gw::InputError for a fabric without contacts or an
/// empty volume, gw::NumericalError when the factorization fails or CG does not converge.
RelaxedStiffness relaxed_stiffness(const Fabric& fabric, const AveragingVolume& vol, const RelaxOptions& opt = {});

}  // namespace gw::analysis
