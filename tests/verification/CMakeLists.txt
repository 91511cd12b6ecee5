# Physics against analytic results (design.md §5).
if(GW_WITH_CONTINUUM)
  gw_add_test(verification_continuum LABEL verification
    SOURCES continuum/test_column_waves.cpp continuum/test_convergence.cpp continuum/test_continuum_wave_app.cpp
            continuum/test_layer_perturbation.cpp continuum/test_damping_chain.cpp continuum/test_bad_input.cpp
            continuum/test_viscosity_source.cpp continuum/test_lateral_uniform.cpp
            continuum/test_field_files.cpp
    LIBS gw_continuum gw_analysis nlohmann_json::nlohmann_json)
  # The app test runs the executable (serially and under mpirun -np 2).
  add_dependencies(verification_continuum continuum_wave)
  target_compile_definitions(verification_continuum PRIVATE GW_CONTINUUM_WAVE_EXE="$<TARGET_FILE:continuum_wave>")
endif()
gw_add_test(verification_dem LABEL verification
  SOURCES dem/test_collision.cpp dem/test_conservation.cpp dem/test_static_packing.cpp
          dem/test_friction_rotation.cpp dem/test_stability.cpp dem/test_waves.cpp
          dem/test_preparation.cpp dem/test_dissipation.cpp dem/test_hertz_mindlin.cpp
  LIBS gw_dem gw_common gw_analysis)
