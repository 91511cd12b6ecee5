# Benchmarks: built with -DGW_BUILD_BENCH=ON, registered with label `bench` (excluded from the default
# test command by `-LE bench`). Figures go to docs/benchmarks.md.
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE gw_dem gw_flags)
add_test(NAME bench_dem COMMAND bench_dem 10000 5)
set_tests_properties(bench_dem PROPERTIES LABELS bench)
# What the probes cost the run loop: the Fig. 4 scene with probes off, every 5 steps and every step.
add_executable(bench_probes bench_probes.cpp)
target_link_libraries(bench_probes PRIVATE gw_dem gw_common gw_flags)
target_compile_definitions(bench_probes PRIVATE GW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_probes COMMAND bench_probes 10000 5)
set_tests_properties(bench_probes PROPERTIES LABELS bench)
# What the particle snapshots cost (output.snapshot_every): off, every 1000 and every 100 steps.
add_test(NAME bench_snapshots COMMAND bench_probes 10000 5 ${PROJECT_SOURCE_DIR}/data/scenes/seed_fig4_periodic.toml
         output.snapshot_every 0,1000,100)
set_tests_properties(bench_snapshots PROPERTIES LABELS bench)
# Random packing preparation (issue 7): damped dynamics vs FIRE, 6000 spheres to P0 = 62 kPa.
add_executable(bench_preparation bench_preparation.cpp)
target_link_libraries(bench_preparation PRIVATE gw_dem gw_flags)
add_test(NAME bench_preparation COMMAND bench_preparation 6000 3)
set_tests_properties(bench_preparation PROPERTIES LABELS bench)
# probe_report: pulse peaks, heights and widths of the wall probes of a run file (docs/seed_experiments.md).
add_executable(probe_report probe_report.cpp)
target_link_libraries(probe_report PRIVATE gw_common gw_hdf5 gw_flags)
add_executable(bench_stiffness bench_stiffness.cpp)
target_link_libraries(bench_stiffness PRIVATE gw_analysis gw_flags)
add_test(NAME bench_stiffness COMMAND bench_stiffness 60 26 160 3)
set_tests_properties(bench_stiffness PROPERTIES LABELS bench)
if(GW_WITH_CONTINUUM)
  # Continuum throughput and work-precision table (docs/benchmarks.md, "Continuum").
  add_executable(bench_continuum bench_continuum.cpp)
  target_link_libraries(bench_continuum PRIVATE gw_continuum gw_flags)
  add_test(NAME bench_continuum COMMAND bench_continuum 3)
  set_tests_properties(bench_continuum PROPERTIES LABELS bench)
  # continuum_wave on random_column, laterally uniform against one element across, alternated
  # (docs/benchmarks.md, "Continuum: lateral resolution").
  add_test(NAME bench_continuum_lateral
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_continuum_lateral.sh $<TARGET_FILE_DIR:continuum_wave> ${PROJECT_SOURCE_DIR} 5)
  set_tests_properties(bench_continuum_lateral PROPERTIES LABELS bench)
endif()
# The checked HDF5 read driver against libhdf5's sec2 driver, every dataset of a file (docs/benchmarks.md).
add_executable(bench_h5_read bench_h5_read.cpp)
target_link_libraries(bench_h5_read PRIVATE gw_common gw_hdf5 gw_flags)
