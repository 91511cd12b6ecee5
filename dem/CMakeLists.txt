# gw_dem: the discrete element engine (particles, contact laws, neighbour search, boundaries,
# integrator, packings, perturbations, probes, fabric export).
add_library(gw_dem STATIC
  particles.cpp
  neighbour_list.cpp
  engine.cpp
  contact_forces.cpp
  pair_kernel_avx512.cpp
  pair_runs.cpp
  pair_springs.cpp
  particle_order.cpp
  domain_decomposition.cpp
  regular_packing.cpp
  diagnostics.cpp
  stability.cpp
  scene_setup.cpp
  run_driver.cpp
  checkpoint.cpp
  run_writer.cpp
  snapshots.cpp
  energy_balance.cpp
  perturbation.cpp
  # random packings (issue 7)
  random_packing.cpp
  fire.cpp
  packing_preparation.cpp
  packing_file.cpp
  random_scene.cpp
)
add_library(gw::dem ALIAS gw_dem)
add_library(grainwave::dem ALIAS gw_dem)
gw_library_interface(gw_dem dem)
target_link_libraries(gw_dem PUBLIC gw_common PRIVATE $<BUILD_INTERFACE:gw_flags>)

option(GW_NATIVE "Compile the DEM kernels for this machine's instruction set (-march=native)" ON)
# The batched contact loop, the integrator's particle loops and the list build are written for the
# vectoriser (the build also inlines nearbyint as one instruction instead of a libm call):
# -fno-math-errno lets sqrt vectorise (no errno branch), -march=native lets them use the machine's
# widest vectors, and -mprefer-vector-width=512 asks GCC for 512-bit vectors where the CPU has them
# (GCC's default for AVX-512 CPUs is 256 bits).
set(GW_KERNEL_FLAGS -fno-math-errno)
if(GW_NATIVE)
  list(APPEND GW_KERNEL_FLAGS -march=native)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mprefer-vector-width=512 GW_HAS_PREFER_VECTOR_WIDTH)
  if(GW_HAS_PREFER_VECTOR_WIDTH)
    list(APPEND GW_KERNEL_FLAGS -mprefer-vector-width=512)
  endif()
endif()
# FIRE's per-step passes over the particles and the preparation's measurement every few steps are
# particle loops of the same kind as the kernels'.
set_source_files_properties(contact_forces.cpp pair_kernel_avx512.cpp engine.cpp neighbour_list.cpp diagnostics.cpp
                            fire.cpp packing_preparation.cpp PROPERTIES COMPILE_OPTIONS "${GW_KERNEL_FLAGS}")
