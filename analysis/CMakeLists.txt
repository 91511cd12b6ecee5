# gw_analysis: homogenization, Christoffel, signal tools (FFTW), dispersion, lattice dynamics.
# Never includes deal.II (design.md §2). One source file per main type; keep the list explicit.
add_library(gw_analysis STATIC
  analysis_version.cpp
  time_of_flight.cpp
  spectrum.cpp
  probe_speeds.cpp
  band_limit.cpp
  fabric.cpp
  tensor4.cpp
  stiffness_tensor.cpp
  relaxed_stiffness.cpp
  contact_hessian.cpp
  rigid_cluster_preconditioner.cpp
  christoffel.cpp
  stiffness_file.cpp
  lattice_dynamics.cpp
  group_velocity.cpp
  damped_waves.cpp
  attenuation.cpp
  effective_medium.cpp
  hertz_fcc.cpp
  power_law_fit.cpp
  wall_burst.cpp
  dispersion.cpp
  probe_series.cpp
  probe_pairs.cpp
  stiffness_reader.cpp
  speed_table.cpp
)
add_library(gw::analysis ALIAS gw_analysis)
add_library(grainwave::analysis ALIAS gw_analysis)
gw_library_interface(gw_analysis analysis)
target_link_libraries(gw_analysis PUBLIC gw_common Eigen3::Eigen PRIVATE PkgConfig::FFTW3 $<BUILD_INTERFACE:gw_flags>)
