#include "apps/stiffness_summary.h"

#include <cstdio>
#include <fstream>

#include "analysis/christoffel.h"
#include "common/errors.h"

namespace gw::apps {
namespace {

using namespace gw::analysis;

nlohmann::json voigt_json(const Tensor4& c) {
  const Matrix6 v = to_voigt(c);
  nlohmann::json rows = nlohmann::json::array();
  for (int a = 0; a < 6; ++a) rows.push_back({v(a, 0), v(a, 1), v(a, 2), v(a, 3), v(a, 4), v(a, 5)});
  return rows;
}

nlohmann::json speeds_json(const Tensor4& c, double rho, const Eigen::Vector3d& dir) {
  const ChristoffelWaves w = christoffel(c, rho, dir);
  return {{"P", w.waves[0].speed}, {"S1", w.waves[1].speed}, {"S2", w.waves[2].speed}};
}

nlohmann::json symmetry_json(const Tensor4& c) {
  const SymmetryReport s = symmetry_report(c);
  return {{"isotropic", s.rel_dist_isotropic}, {"transverse_z", s.rel_dist_transverse_z}, {"cubic", s.rel_dist_cubic}};
}

/// Rank of a time-of-flight method: cross-correlation uses the whole pulse, peak and threshold one point.
int method_rank(const std::string& m) { return m == "cross_correlation" ? 0 : m == "peak" ? 1 : 2; }

}  // namespace

MeasuredSpeeds read_measured_speeds(const std::vector<std::string>& files, char axis) {
  MeasuredSpeeds out;
  int rank_p = 99, rank_s = 99;
  for (const std::string& name : files) {
    std::ifstream in(name);
    if (!in) throw InputError(name, "--speeds", "cannot open the speeds file");
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(name, "--speeds", std::string("not JSON: ") + e.what());
    }
    if (!j.contains("wave_speeds") || !j["wave_speeds"].is_array() || j["wave_speeds"].empty())
      throw InputError(name, "wave_speeds", "no wave speeds (a dem_run --summary file is expected)");
    for (const auto& e : j["wave_speeds"]) {
      const std::string sig = e.value("signal", ""), method = e.value("method", "");
      const double v = e.value("speed", 0.0);
      const bool p = sig.rfind(std::string("v_") + axis, 0) == 0 || sig.rfind("wall sigma_n", 0) == 0;
      const bool s = !p && sig.rfind("v_", 0) == 0;
      const int rank = method_rank(method);
      if (p && rank < rank_p) out.v_p = v, rank_p = rank;
      if (s && rank < rank_s) out.v_s = v, rank_s = rank;
    }
    out.source += (out.source.empty() ? "" : ", ") + name;
  }
  return out;
}

nlohmann::json summary_json(const StiffnessResult& r, const Eigen::Matrix3d& stress, const std::string& volume_kind,
                            const MeasuredSpeeds& measured, bool has_walls) {
  const Tensor4& ca = r.affine.total;
  const Tensor4& cn = r.affine.normal;
  const double rho = r.affine.rho_bulk;
  const Eigen::Matrix3d& s0 = r.affine.initial_stress;  // σ⁰ with the prestress, else 0: the speeds of C + δ_ik σ⁰_jl
  // The seed's comparison (§3): C_zzzz / C_zzxx from the normal contributions only, against (v_P/v_S)².
  nlohmann::json seed = {{"Czzzz_over_Czzxx_normal", cn(2, 2, 2, 2) / cn(2, 2, 0, 0)}};
  if (measured.v_p > 0 && measured.v_s > 0) {
    seed["v_P"] = measured.v_p;
    seed["v_S"] = measured.v_s;
    seed["vP_over_vS_squared"] = (measured.v_p / measured.v_s) * (measured.v_p / measured.v_s);
    seed["speeds_source"] = measured.source;
  }
  nlohmann::json j = {
      {"C_voigt_affine", voigt_json(ca)},
      {"C_voigt_relaxed", voigt_json(r.relaxed.relaxed)},
      {"C_voigt_affine_normal", voigt_json(cn)},
      {"eta_voigt_affine", voigt_json(r.viscosity.total)},
      {"viscosity_estimate", "affine (dashpots gamma_n, gamma_t in place of k_n, k_t) [Pa s]"},
      {"column", {{"lo", {r.column_lo[0], r.column_lo[1], r.column_lo[2]}},
                  {"hi", {r.column_hi[0], r.column_hi[1], r.column_hi[2]}},
                  {"source", r.column_source}}},
      {"rho_bulk", rho},
      {"volume", r.affine.volume},
      {"volume_kind", volume_kind},
      {"stress_voigt", {stress(0, 0), stress(1, 1), stress(2, 2), stress(1, 2), stress(0, 2), stress(0, 1)}},
      {"pressure", stress.trace() / 3.0},
      {"normal_only", r.normal_only},
      {"n_particles", r.n_particles},
      {"n_contacts", r.affine.n_contacts},
      {"n_wall_contacts", r.affine.n_wall_contacts},
      {"n_rattlers", r.relaxed.n_rattlers},
      {"cg_iterations", r.relaxed.iterations},
      {"solver_residual", r.relaxed.residual},
      {"scene_direction", {r.scene_direction[0], r.scene_direction[1], r.scene_direction[2]}},
      {"prestress", r.prestress},
      {"initial_stress_voigt", {s0(0, 0), s0(1, 1), s0(2, 2), s0(1, 2), s0(0, 2), s0(0, 1)}},
      {"speeds", {{"affine", speeds_json(wave_tensor(ca, s0), rho, r.scene_direction)},
                  {"relaxed", speeds_json(wave_tensor(r.relaxed.relaxed, s0), rho, r.scene_direction)}}},
      {"seed_comparison", seed},
      {"symmetry_affine", symmetry_json(ca)},
      {"symmetry_relaxed", symmetry_json(r.relaxed.relaxed)}};
  if (has_walls)
    j["note"] = "wall-bounded run: the relaxed tensor (for any volume) is the response of the whole column, whose fluctuations "
                "may contain a macroscopic strain along the wall normal (e.g. shear parallel to frictionless walls "
                "relaxes to zero); the bulk relaxed tensor is that of the periodic scene";
  return j;
}

void print_summary(const nlohmann::json& j) {
  std::printf("stiffness_from_fabric: %d particles, %d contacts + %d wall contacts, volume %s V = %.6g m^3, "
              "rho_bulk = %.6g kg/m^3, pressure of the fabric = %.6g Pa\n",
              j["n_particles"].get<int>(), j["n_contacts"].get<int>(), j["n_wall_contacts"].get<int>(),
              j["volume_kind"].get<std::string>().c_str(), j["volume"].get<double>(), j["rho_bulk"].get<double>(),
              j["pressure"].get<double>());
  for (const char* key : {"C_voigt_affine", "C_voigt_relaxed", "eta_voigt_affine"}) {
    std::printf("%s [%s] (xx yy zz yz xz xy):\n", key, key[0] == 'e' ? "Pa s" : "Pa");
    for (const auto& row : j[key]) {
      for (const auto& v : row) std::printf(" %12.5e", v.get<double>());
      std::printf("\n");
    }
  }
  if (j["prestress"].get<bool>())
    std::printf("prestress: C is the Green-Lagrange tensor C^eta; speeds of C^eta + delta_ik sigma0_jl, sigma0 (tension "
                "positive) xx yy zz = %.6g %.6g %.6g Pa\n",
                j["initial_stress_voigt"][0].get<double>(), j["initial_stress_voigt"][1].get<double>(),
                j["initial_stress_voigt"][2].get<double>());
  for (const char* kind : {"affine", "relaxed"}) {
    const auto& s = j["speeds"][kind];
    std::printf("speeds along the scene axis (%s): P %.4g, S1 %.4g, S2 %.4g m/s\n", kind, s["P"].get<double>(),
                s["S1"].get<double>(), s["S2"].get<double>());
  }
  const auto& col = j["column"];
  std::printf("continuum column (%s): [%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g] m\n",
              col["source"].get<std::string>().c_str(), col["lo"][0].get<double>(), col["hi"][0].get<double>(),
              col["lo"][1].get<double>(), col["hi"][1].get<double>(), col["lo"][2].get<double>(),
              col["hi"][2].get<double>());
  const auto& seed = j["seed_comparison"];
  std::printf("seed ratio C_zzzz/C_zzxx (normal contributions) = %.6g", seed["Czzzz_over_Czzxx_normal"].get<double>());
  if (seed.contains("vP_over_vS_squared"))
    std::printf(" vs (v_P/v_S)^2 = (%.4g/%.4g)^2 = %.6g", seed["v_P"].get<double>(), seed["v_S"].get<double>(),
                seed["vP_over_vS_squared"].get<double>());
  std::printf("\n");
  if (j.contains("note")) std::printf("note: %s\n", j["note"].get<std::string>().c_str());
}

}  // namespace gw::apps
