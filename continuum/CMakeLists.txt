# gw_continuum: the deal.II elastodynamics solver; the only code that includes deal.II headers.
add_library(gw_continuum STATIC
  continuum_version.cpp
  voigt_stiffness.cpp
  elastic_operator.cpp
  column_space.cpp
  elastic_wave_solver.cpp
  solver_fields.cpp
  field_output.cpp
  field_series.cpp
  probe_writer.cpp
  column_setup.cpp
  time_loop.cpp
)
add_library(gw::continuum ALIAS gw_continuum)
add_library(grainwave::continuum ALIAS gw_continuum)
gw_library_interface(gw_continuum continuum)
# deal.II's imported targets (deal.ii, deal.ii.g) carry its include directories as SYSTEM, so its headers do not trip
# -Werror; DEAL_II_SETUP_TARGET would add them as ordinary includes.
# deal.IIConfig.cmake only names its targets file; importing it is up to the consumer.
if(NOT TARGET deal.ii)
  include(${DEAL_II_TARGET_CONFIG})
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_link_libraries(gw_continuum PUBLIC deal.ii.g)
else()
  target_link_libraries(gw_continuum PUBLIC deal.ii)
endif()
# deal.II's include directories (its own, MPI, Trilinos, ...) as SYSTEM for the same reason.
target_include_directories(gw_continuum SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
# deal.II's compile flags for its build type, minus the choices of Debian's own package build:
# DEAL_II_CXX_FLAGS carries that build's "-g -O2" and a -ffile-prefix-map of its build tree, which came
# after CMAKE_CXX_FLAGS_<CONFIG> on the command line and so overrode the build type (Release compiled at
# -O2 with debug info: ~20 MB of DWARF in continuum_wave, docs/benchmarks.md). Optimisation and debug
# levels are left to CMAKE_BUILD_TYPE; the rest (warning switches, -fPIC, _FORTIFY_SOURCE, the release
# unrolling flags) is kept. PRIVATE: only this library's sources include deal.II headers (design.md §2).
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(GW_DEAL_II_FLAGS "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_DEBUG}")
else()
  set(GW_DEAL_II_FLAGS "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_RELEASE}")
endif()
separate_arguments(GW_DEAL_II_FLAGS UNIX_COMMAND "${GW_DEAL_II_FLAGS}")
list(FILTER GW_DEAL_II_FLAGS EXCLUDE REGEX "^(-g[a-z0-9]*|-O[0-9sgz]?|-ffile-prefix-map=.*)$")
target_compile_options(gw_continuum PRIVATE ${GW_DEAL_II_FLAGS})
target_link_libraries(gw_continuum PUBLIC gw_common PRIVATE $<BUILD_INTERFACE:gw_flags>)
