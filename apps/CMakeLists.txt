# Thin mains: parse the command line and the scene, call the library, write files.
add_executable(dem_run dem_run.cpp dem_run_disk.cpp dem_run_summary.cpp run_speeds.cpp)
target_link_libraries(dem_run PRIVATE gw_dem gw_analysis gw_common CLI11::CLI11 nlohmann_json::nlohmann_json gw_flags)
add_executable(stiffness_from_fabric stiffness_from_fabric.cpp stiffness_summary.cpp)
target_link_libraries(stiffness_from_fabric PRIVATE gw_analysis gw_common CLI11::CLI11 nlohmann_json::nlohmann_json gw_flags)
if(GW_WITH_CONTINUUM)
  add_executable(continuum_wave continuum_wave.cpp)
  target_link_libraries(continuum_wave PRIVATE gw_continuum gw_common CLI11::CLI11 nlohmann_json::nlohmann_json gw_flags)
endif()
add_executable(wave_report wave_report.cpp report_sections.cpp report_scaling.cpp report_dispersion.cpp report_attenuation.cpp report_space_time.cpp)
target_link_libraries(wave_report PRIVATE gw_analysis gw_common CLI11::CLI11 nlohmann_json::nlohmann_json gw_flags)
# The plotting layer (matplotlib) lives next to the executable, where wave_report looks for it.
configure_file(wave_report_plot.py ${CMAKE_CURRENT_BINARY_DIR}/wave_report_plot.py COPYONLY)
