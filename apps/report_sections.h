#pragma once
/// \file report_sections.h
/// The sections of wave_report's report.json: every number a figure or table of the report shows,
/// computed here by the C++ analysis (the plotting script only draws). Each section is omitted when its
/// input is absent (no walls, no layers, not periodic, no stiffness.h5, no continuum.h5).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/fabric.h"
#include "analysis/probe_pairs.h"
#include "analysis/probe_series.h"
#include "analysis/speed_table.h"
#include "analysis/stiffness_reader.h"
#include "common/h5_file.h"

namespace report {

/// One model's probes and how its speeds are timed.
struct ModelProbes {
  std::string label;                   ///< "DEM", "continuum"
  std::string scene_name;              ///< the scene's scene.name (else its file name)
  gw::analysis::ProbeSeries probes;
  gw::analysis::PairSpec spec;
  std::vector<gw::analysis::ProbePair> pairs;  ///< probe_pairs(probes, spec)
  bool shifted_start = false;          ///< perturbation.type = "layer_shift": layers start displaced
};

/// Reads `<group>/probes` of `path` and the pair spec from the file's scene text and /box.
ModelProbes read_model(const std::string& path, const std::string& label, const std::string& group = "");

/// Wall stresses Δσ_n / P0 of every wall and model over time (seed Fig. 2).
nlohmann::json wall_section(const std::vector<const ModelProbes*>& models);

/// The receiver wall's Δσ_n / P0 of every run of a sweep (seed Fig. 3) and the DEM speeds per value.
nlohmann::json sweep_section(const std::string& path, std::vector<gw::analysis::SpeedRow>* rows);

/// The timed layer signal and the layer stress of the wave at sender and receiver (seed Fig. 4).
nlohmann::json layer_section(const std::vector<const ModelProbes*>& models);

/// Power spectra at the two probes (direct arrival only) and their ratio |H|. The first probe of a
/// periodic column is the perturbed layer itself, so |H| is a transfer from the source, not an
/// attenuation (attenuation_section() measures that).
nlohmann::json spectra_section(const std::vector<const ModelProbes*>& models);

/// A continuum's plane-wave material along the propagation axis (report_attenuation.cpp).
struct KelvinVoigt {
  double modulus = 0;    ///< C_{acac} [Pa]
  double viscosity = 0;  ///< eta_{acac} [Pa s] (0: undamped)
  double rho = 0;        ///< [kg/m^3]
};

/// C, eta and rho a continuum.h5 ran with (/continuum) for a wave along `axis` polarized along
/// `component`; nullopt for a file without them.
std::optional<KelvinVoigt> continuum_material(const gw::h5::File& continuum, int axis, int component);

/// Attenuation alpha(f) and phase and group velocities of each model from the layers between two receivers
/// downstream of the source (the driven wall, or the perturbed layer of a periodic column), windowed
/// alike from the first possible arrival to the first unwanted one (analysis/wall_burst.h), on the band
/// where the first receiver has >= 3e-2 of its peak amplitude; with the exact references: the layer chain
/// of `fabric` (a regular packing along its layers) and the Kelvin–Voigt continuum `continuum`.
/// `bound_speed` [m/s] bounds the pulse's speed where no lattice does (0: none; e.g. the affine
/// Christoffel speed of a random packing, above its long-wave speeds), enlarged by 10 %.
nlohmann::json attenuation_section(const std::vector<const ModelProbes*>& models,
                                   const std::optional<gw::analysis::Fabric>& fabric,
                                   const std::optional<KelvinVoigt>& continuum, double bound_speed = 0);

/// k–ω map of the wave's layer field, DEM mode fits, lattice branches and the continuum line ω = c k.
/// Appends the DEM long-wave and lattice long-wave speeds to `rows`.
nlohmann::json dispersion_section(const ModelProbes& dem, const std::optional<gw::analysis::Fabric>& fabric,
                                  const std::optional<gw::analysis::StiffnessSummary>& stiffness,
                                  std::vector<gw::analysis::SpeedRow>* rows);

/// The energy balance of a run file (docs/hdf5_schema.md /energy): the dashpot and sliding work and the
/// residual E + D − W − E0 over time, each as a fraction of the energy put in; null for a file that
/// has no measured dissipation (written before dem_run measured it) or no energy series.
nlohmann::json energy_section(const gw::h5::File& run);

/// Voigt forms, density and volume of the stiffness file.
nlohmann::json stiffness_section(const gw::analysis::StiffnessSummary& s);

/// The speeds table.
nlohmann::json speeds_json(const std::vector<gw::analysis::SpeedRow>& rows);

}  // namespace report
