# gw_continuum: the deal.II elastodynamics solver; the only code that includes deal.II headers.
add_library(gw_continuum STATIC
  continuum_version.cpp
  voigt_stiffness.cpp
  elastic_operator.cpp
  elastic_wave_solver.cpp
  solver_fields.cpp
  probe_writer.cpp
  column_setup.cpp
)
add_library(gw::continuum ALIAS gw_continuum)
target_include_directories(gw_continuum PUBLIC ${PROJECT_SOURCE_DIR})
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
separate_arguments(GW_DEAL_II_FLAGS UNIX_COMMAND "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_RELEASE}")
target_compile_options(gw_continuum PUBLIC ${GW_DEAL_II_FLAGS})
target_link_libraries(gw_continuum PUBLIC gw_common PRIVATE gw_flags)
