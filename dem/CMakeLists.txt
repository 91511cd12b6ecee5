# gw_dem: the discrete element engine (particles, contact laws, neighbour search, boundaries,
# integrator, packings, perturbations, probes, fabric export).
add_library(gw_dem STATIC
  particles.cpp
  neighbour_list.cpp
  engine.cpp
  regular_packing.cpp
  diagnostics.cpp
  stability.cpp
  scene_setup.cpp
  run_driver.cpp
  run_writer.cpp
)
add_library(gw::dem ALIAS gw_dem)
target_include_directories(gw_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gw_dem PUBLIC gw_common PRIVATE gw_flags)
