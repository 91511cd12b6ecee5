#pragma once
/// \file report_sections.h
/// The sections of wave_report's report.json: every number a figure or table of the report shows,
/// computed here by the C++ analysis (the plotting script only draws). Each section is omitted when its
/// input is absent (no walls, no layers, not periodic, no stiffness.h5, no continuum.h5).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/band_limit.h"
#include "analysis/fabric.h"
#include "analysis/probe_pairs.h"
#include "analysis/probe_series.h"
#include "analysis/speed_table.h"
#include "analysis/stiffness_reader.h"
#include "common/continuum_schema.h"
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
  bool layer_start = false;            ///< perturbation.type = "layer_*": started by a layer perturbation
  int source_half_width = 0;           ///< perturbation.half_width W: the start moves layers source ± W
  int n_layers = 0;                    ///< packing.n_layers (regular) or probes.n_slabs (random)
  std::optional<gw::continuum_h5::Model> continuum;  ///< a continuum.h5's /continuum and /box
};

/// Reads `<group>/probes` of `path`, the pair spec from the file's scene text and /box, and a continuum
/// file's model: the file is opened once.
ModelProbes read_model(const std::string& path, const std::string& label, const std::string& group = "");

/// Wall stresses Δσ_n / P0 of every wall and model over time (seed Fig. 2).
nlohmann::json wall_section(const std::vector<const ModelProbes*>& models);

/// One run of a sweep: its swept value, its DEM speeds, and its bulk density Σ m / V (periodic box; 0 else).
struct SweepRun {
  std::string value;                          ///< the swept key's value, as the file records it
  std::vector<gw::analysis::SpeedRow> rows;   ///< measured DEM speeds
  double rho_bulk = 0;                        ///< [kg/m³]
};

/// The receiver wall's Δσ_n / P0 of every run of a sweep (seed Fig. 3; null without two walls); appends the
/// DEM speeds per value to `rows` and each run to `runs`.
nlohmann::json sweep_section(const std::string& path, std::vector<gw::analysis::SpeedRow>* rows,
                             std::vector<SweepRun>* runs);

/// Speeds against a numeric swept value (e.g. packing.pressure) for each wave and estimator, with the
/// power-law exponent of each (analysis/power_law_fit.h), and the moduli ρ v² (P-wave modulus from P,
/// shear modulus from S) with theirs; null unless every value is a number > 0 and two values carry a
/// speed of the same wave and estimator.
nlohmann::json scaling_section(const std::string& key, const std::vector<SweepRun>& runs);

/// The band a DEM and its continuum are compared in (layer signals of a periodic column started by a
/// layer perturbation), from what the continuum file knows, and the continuum's own speed bound.
struct LayerBand {
  gw::analysis::Band band;  ///< raised cosine from f_stop / 2 to f_stop (analysis/band_limit.h)
  double c_wave = 0;        ///< the continuum's speed of the timed wave along the axis [m/s]
  double c_max = 0;         ///< its fastest wave along the axis: no part of its pulse is faster [m/s]
};

/// The layer band of the continuum `cont` (read by read_model), or none when its column was not
/// started by a layer perturbation. f_stop is the frequency of the timed wave at the layer grid's zone
/// edge, c_wave / (2 h) (wavelength 2 h, h = the column's height over packing.n_layers, or over
/// probes.n_slabs for a random packing): a layer signal represents no shorter wave, the lattice's
/// branches end below it (a chain's at c / (pi h)), and continuum_wave sizes its mesh to resolve that
/// wavelength of the slowest wave at continuum.nodes_per_wavelength, so every mesh it builds resolves
/// the band and differs only above it. f_stop is lowered to where the file's own mesh (n_cells,
/// degree) has 5 nodes per wavelength of the slowest wave, should a mesh be coarser.
std::optional<LayerBand> layer_band(const ModelProbes& cont);

/// The layer pairs of `pairs` low-passed to `band` (wall pairs as they are); a pair without a speed
/// bound gets `v_max` (probe_speeds.h).
std::vector<gw::analysis::ProbePair> band_limited_pairs(const std::vector<gw::analysis::ProbePair>& pairs,
                                                        const gw::analysis::Band& band, double v_max);

/// The timed layer signal and the layer stress of the wave at sender and receiver (seed Fig. 4), each
/// low-passed to `band` when given (both models alike).
nlohmann::json layer_section(const std::vector<const ModelProbes*>& models, const gw::analysis::Band* band = nullptr);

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

/// C, eta and rho the continuum `cont` ran with (/continuum) for a wave along `axis` polarized along
/// `component`; nullopt for a file without them.
std::optional<KelvinVoigt> continuum_material(const ModelProbes& cont, int axis, int component);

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

/// The space–time picture: the timed layer field over (z, t) of each model with >= 8 layer planes (each
/// plane less its first sample), thinned to <= 400 times and 240 planes, and the fronts of each model's
/// cross-correlation (else peak) layer speed from `rows`, drawn from the source (a periodic column's
/// perturbed layer, both ways round; a driven wall, with its echo).
nlohmann::json space_time_section(const std::vector<const ModelProbes*>& models,
                                  const std::vector<gw::analysis::SpeedRow>& rows);

/// The energy balance of a run file (docs/hdf5_schema.md /energy): the dashpot and sliding work and the
/// residual E + D − W − E0 over time, each as a fraction of the energy put in; null for a file that
/// has no measured dissipation (written before dem_run measured it) or no energy series.
nlohmann::json energy_section(const gw::h5::File& run);

/// Voigt forms, density and volume of the stiffness file.
nlohmann::json stiffness_section(const gw::analysis::StiffnessSummary& s);

/// The speeds table.
nlohmann::json speeds_json(const std::vector<gw::analysis::SpeedRow>& rows);

}  // namespace report
