gw_add_test(unit_common LABEL unit
  SOURCES common/test_scene.cpp common/test_h5_file.cpp common/test_pulse.cpp common/test_temp_output.cpp
          common/test_stiffness_schema.cpp common/test_probe_schema.cpp common/test_fabric_schema.cpp
          common/test_continuum_schema.cpp common/test_memory_limit.cpp
  LIBS gw_common gw_hdf5)
gw_add_test(unit_analysis LABEL unit
  SOURCES analysis/test_time_of_flight.cpp analysis/test_spectrum.cpp analysis/test_band_limit.cpp
          analysis/test_stiffness_affine.cpp analysis/test_stiffness_relaxed.cpp
          analysis/test_stiffness_relaxed_walls.cpp
          analysis/test_stiffness_christoffel.cpp analysis/test_stiffness_fabric_io.cpp
          analysis/test_stiffness_viscosity.cpp
          analysis/test_lattice_dynamics.cpp analysis/test_dispersion.cpp analysis/test_probe_series.cpp
          analysis/test_probe_pairs.cpp analysis/test_speed_table.cpp analysis/test_group_velocity.cpp
          analysis/test_damped_waves.cpp analysis/test_attenuation.cpp analysis/test_effective_medium.cpp
          analysis/test_stiffness_prestress.cpp analysis/test_hertz_fcc.cpp
          analysis/test_power_law_fit.cpp
  LIBS gw_analysis)
gw_add_test(unit_dem LABEL unit
  SOURCES dem/test_contact_law.cpp dem/test_neighbour_list.cpp dem/test_scene_errors.cpp dem/test_perturbation.cpp
          dem/test_random_packing.cpp dem/test_pair_kernel.cpp dem/test_pair_runs.cpp dem/test_contact_sample.cpp
          dem/test_particle_order.cpp dem/test_checkpoint.cpp dem/test_scene_limits.cpp dem/test_law_linearisation.cpp
          dem/test_domain_decomposition.cpp dem/test_snapshot_files.cpp
  LIBS gw_dem gw_common)
