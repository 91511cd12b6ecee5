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
/// before solving. The prestress (geometric) stiffness of the loaded contacts, an O(δ/ℓ) effect, is
/// neglected by default. On request (RelaxOptions::prestress) each pair contact adds k_g P on the centres'
/// relative displacement d = u_i − u_j + ε·l, k_g = −f_n/ℓ (stiffness_tensor.h): H gains Σ B_uᵀ k_g P B_u
/// (B_u q = u_i − u_j), Ξ gains Σ B_uᵀ k_g P L, and A the C^f term, so that `affine` and `relaxed` are the
/// Green–Lagrange tensors C^η and the wave tensor is C^η + δ_ik σ⁰_jl (wave_tensor()). The skew part W of
/// the displacement gradient needs no relaxation of its own: the rotations θ = ω absorb it in Δ, and its
/// geometric load on particle p, −ω × Σ_c f_n n_c (normals towards p), vanishes when the normal forces
/// balance on every particle (a static frictionless packing; with friction the neglected geometric terms of
/// f_t are of the same size). H with the geometric part stays positive semidefinite for a stable packing;
/// an indefinite one (the prestress beating the springs: the packing is unstable at fixed strain) is
/// refused with gw::NumericalError, by CG on a search block of negative curvature and by LDLᵀ on a negative
/// pivot. Periodic packings need nothing special: l is the minimum-image branch and q is one
/// value per particle, so the fluctuation is periodic by construction.
///
/// For a slab the stress response is averaged over the slab with the contact weights w_c of
/// select_volume(): C = (A_w − Ξ_wᵀ H⁺ Ξ)/V, symmetrized (for the box, w = 1 and it is exact).
///
/// Wall contacts (walls of infinite mass that follow the affine strain, contact point on the wall plane
/// at arm a − δ) always enter H and Ξ with B_w q = u_p + (a − δ) n×θ_p; they enter A_w and Ξ_w with the
/// weights of select_volume() (1 for a `walls` volume, else 0). The walls pin the rigid translations
/// along their normals, so a walled packing relaxes non-trivially even when its interior is a lattice.
///
/// Walls that hold no tangential spring (frictionless, or every wall contact sliding) cannot impose the
/// tangential part of the boundary displacement: the minimizer slides the layers along them, the
/// fluctuation q_t = −2 ε_tz z (with θ = −ε_tz e_z × e_t) that undoes a shear parallel to the walls at
/// no energy cost, and the relaxed shear moduli C_tztz vanish. (The rigid translation of the whole column
/// along the walls is a zero mode of H too, but orthogonal to Ξ and harmless.) That fluctuation has a
/// non-zero mean gradient, ⟨∂q_t/∂z⟩ ≠ 0, so the column's mean strain would no longer be the imposed ε,
/// against Hill's condition ⟨∇u⟩ = ε (Hill 1963, J. Mech. Phys. Solids 11, 357). The boundary condition
/// of homogenization with prescribed boundary displacements (u = ε·x on ∂V: kinematic uniform boundary
/// conditions; Miehe & Dettmar 2004, Comput. Methods Appl. Mech. Engrg. 193, 225, for particle
/// aggregates) is applied where the walls cannot: the particles touching such a pair of walls are pinned
/// along the walls, q_t = 0 (their tangential translations leave the fluctuation space), while the wall
/// springs keep holding them along the normal. The weaker constraint q̄_t^+ = q̄_t^− (mean over the
/// wall layers, Mesarovic & Padbidri 2005, Phil. Mag. 85, 65) fails on real packings: a loose particle
/// on a wall (one pair contact, say) can move alone at almost no cost and satisfy it by itself. Pinning
/// is the stiff side of the bounds C_pinned ≥ C_periodic (Huet 1990, J. Mech. Phys. Solids 38, 813), a
/// boundary layer of a few particles, so its effect decays with the column height. Walls with tangential
/// springs impose the tangential displacement through them (their compliance is part of the material, as
/// for the normal springs) and pin nothing. A single wall (free opposite surface) pins nothing either:
/// such a column has no shear stiffness parallel to its surface.
///
/// Accuracy (CG). For the box and the `walls` volume (Ξ_w = Ξ) the correction is evaluated in the
/// energy form  Ξᵀ X + Xᵀ Ξ − Xᵀ H X,  whose error for X = H⁺Ξ + E is −Eᵀ H E: quadratic in the
/// solution error, one-sided (the computed C_relaxed is an upper bound) and |ΔC_ab| ≤ ‖e_a‖_H ‖e_b‖_H / V.
/// Block CG from X_0 = 0 is a Galerkin method (Xᵀ R = 0), so Eᵀ H E = Ξᵀ H⁺ Ξ − Xᵀ Ξ and step k lowers
/// it by a known positive semidefinite matrix (Hestenes & Stiefel 1952 for one column; Strakoš & Tichý
/// 2002, ETNA 13, 56): ‖e_c‖²_H is the sum of the diagonal decrements still to come. The sum over the
/// last d = 10 steps, extrapolated by the geometric ratio of two successive windows, estimates it.
/// Iteration stops when every column has ‖e_c‖²_H ≤ ε A_max (A_max the largest Mandel diagonal entry of
/// the weighted affine matrix A_w), so every entry of the Mandel matrix of C_relaxed is within
/// ε · max_c C_affine,cc of its exact value, up to the reliability of the estimate (a lower bound of the
/// tail if the convergence stalls and then resumes; measured against a converged solve, docs/benchmarks.md).
/// For a slab the correction Ξ_wᵀX is linear in E: |Ξ_w,aᵀ e_b| ≤ (Ξ_w,aᵀ H⁺ Ξ_w,a)^½ ‖e_b‖_H ≤
/// (A_w,aa)^½ ‖e_b‖_H (since Ξ_wᵀ H_w⁺ Ξ_w ≤ A_w for H_w = Σ w B_cᵀK_cB_c ≤ H), so the columns stop at
/// ‖e_c‖²_H ≤ ε² A_max for the same bound.
#include "analysis/fabric.h"
#include "analysis/rigid_cluster_preconditioner.h"
#include "analysis/stiffness_tensor.h"
#include "analysis/tensor4.h"

namespace gw::analysis {

/// Linear solver for H x = Ξ.
/// CG is the default: the simplicial LDLᵀ fill-in on a 3-D contact network is nearly dense (530 s on a
/// 6400-particle packing); timings of CG in docs/benchmarks.md ("Stiffness from fabric").
enum class RelaxSolver {
  kConjugateGradient,  ///< block CG on the six columns, preconditioned by rigid clusters (rigid_cluster_preconditioner.h)
  kLdlt                ///< sparse LDLᵀ (Eigen SimplicialLDLT, AMD ordering) of H + η diag(H); small packings only
};

/// Options of relaxed_stiffness().
struct RelaxOptions {
  bool normal_only = false;               ///< drop the tangential springs
  RelaxSolver solver = RelaxSolver::kConjugateGradient;  ///< linear solver
  double regularization = 1e-12;          ///< η of kLdlt: relative diagonal shift that regularizes zero modes [1]
  double tolerance = 1e-10;               ///< ε of kConjugateGradient: error of C ≤ ε · max_c C_affine,cc (Mandel; header) [1]
  RigidClusterOptions preconditioner;     ///< clusters and smoother of kConjugateGradient
  bool pin_walls = true;                  ///< pin the wall particles along walls without tangential springs (header)
  bool prestress = false;                 ///< add the geometric stiffness of the loaded pair contacts (header)
};

/// Affine and relaxed tensors and the solver diagnostics.
struct RelaxedStiffness {
  Tensor4 affine;            ///< C_affine from A/V (equals affine_stiffness().total) [Pa]
  Tensor4 relaxed;           ///< C_relaxed (C^η with the prestress) [Pa]
  Eigen::Matrix3d initial_stress = Eigen::Matrix3d::Zero();  ///< σ⁰ with the prestress (stiffness_tensor.h), else 0 [Pa]
  Matrix6 correction;        ///< Mandel matrix of (1/V) Ξᵀ H⁺ Ξ (positive semidefinite for the box) [Pa]
  double volume = 0;         ///< averaging volume [m³]
  double rho_bulk = 0;       ///< Σ m / V [kg/m³]
  std::size_t n_dof = 0;     ///< degrees of freedom kept in H
  std::size_t n_rattlers = 0;  ///< particles without a stiff contact (all 6 DOFs removed)
  std::size_t n_dropped = 0;   ///< DOFs removed in total (zero rows of H)
  std::size_t n_pinned = 0;  ///< tangential translations of wall particles pinned (header; not in n_dof, not in n_dropped)
  std::size_t n_clusters = 0;  ///< rigid clusters of the CG preconditioner (0 for LDLᵀ)
  int iterations = 0;        ///< block CG iterations (one product with H for all six columns each; 0 for LDLᵀ)
  double residual = 0;       ///< largest ‖Ξ_c − H x_c‖/s_c over the 6 columns, s_c = √(Σ_contacts ‖Ξ_c col‖²) [1]
  double error_estimate = 0; ///< CG: estimated bound of |ΔC_ab| / max_c C_affine,cc (header; ≤ tolerance) [1]
};

/// Relaxed stiffness of `fabric` over `vol`. Throws gw::InputError for a fabric without contacts or an
/// empty volume, gw::NumericalError when the factorization fails, CG does not converge or H is indefinite.
RelaxedStiffness relaxed_stiffness(const Fabric& fabric, const AveragingVolume& vol, const RelaxOptions& opt = {});

}  // namespace gw::analysis
