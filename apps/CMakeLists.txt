# Thin mains: parse the command line and the scene, call the library, write files.
add_executable(dem_run dem_run.cpp)
target_link_libraries(dem_run PRIVATE gw_dem gw_common CLI11::CLI11 nlohmann_json::nlohmann_json gw_flags)
