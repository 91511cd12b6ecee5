# gw_dem: the discrete element engine (particles, contact laws, neighbour search, boundaries,
# integrator, packings, perturbations, probes, fabric export).
add_library(gw_dem STATIC
  particles.cpp
  neighbour_list.cpp
  engine.cpp
  contact_forces.cpp
  contact_eval.cpp
  hertz_restitution.cpp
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
set(GW_MARCH "" CACHE STRING
    "Instruction set of the DEM kernels (-march=<value>, e.g. x86-64-v2, x86-64-v3, skylake-avx512); overrides GW_NATIVE")
# The batched contact kernel runs the contact law (contact_law.h) on std::experimental::native_simd<double>,
# whose width follows -march: 2 lanes for x86-64(-v2) (SSE2), 4 for x86-64-v3 / AVX2, 8 for AVX-512
# (which also compiles in pair_kernel_avx512.cpp). The integrator's particle loops and the list build are
# written for the vectoriser (the build also inlines nearbyint as one instruction instead of a libm
# call): -fno-math-errno lets sqrt vectorise (no errno branch), -march lets them use the target's
# widest vectors, and -mprefer-vector-width=512 asks GCC for 512-bit vectors where the CPU has them
# (GCC's default for AVX-512 CPUs is 256 bits). GW_MARCH builds for another machine than this one
# (CI: -DGW_MARCH=x86-64-v2 checks the SIMD path on an instruction set without AVX).
set(GW_KERNEL_FLAGS -fno-math-errno)
if(GW_MARCH)
  list(APPEND GW_KERNEL_FLAGS -march=${GW_MARCH})
elseif(GW_NATIVE)
  list(APPEND GW_KERNEL_FLAGS -march=native)
endif()
if(GW_MARCH OR GW_NATIVE)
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
