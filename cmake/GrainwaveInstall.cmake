# The installed tree and the CMake package (find_package(grainwave) gives grainwave::common, ::dem,
# ::analysis and, when built, ::continuum, with their dependencies found by grainwaveConfig.cmake).
#   include/grainwave/<room>/*.h   public headers, included as "dem/engine.h" like inside the project
#   lib/libgw_<room>.a              the libraries (static)
#   lib/cmake/grainwave/            grainwaveConfig.cmake, its version file and the exported targets
#   bin/                            the four tools and the report's plotting script
#   share/grainwave/scenes/         the shipped scenes
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(GW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/grainwave)

# Usage requirements of a room's library `target`, exported as grainwave::<name>: the project root is
# the include directory in the build tree, include/grainwave in the installed one.
function(gw_library_interface target name)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/grainwave>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
endfunction()

# Called once every room exists: the install rules and the package files.
function(gw_install)
  set(libs gw_common gw_dem gw_analysis)
  if(GW_WITH_CONTINUUM)
    list(APPEND libs gw_continuum)
  endif()
  # gw_hdf5 (the OpenMPI flavour's include directory and library, design.md §7) is a link-only
  # dependency of the static gw_common: exported with it, under an internal name.
  set_target_properties(gw_hdf5 PROPERTIES EXPORT_NAME detail_hdf5)
  install(TARGETS ${libs} gw_hdf5 EXPORT grainwaveTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(tools dem_run stiffness_from_fabric wave_report)
  if(GW_WITH_CONTINUUM)
    list(APPEND tools continuum_wave)
  endif()
  install(TARGETS ${tools} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # wave_report looks for its plotting layer next to its own executable.
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/apps/wave_report_plot.py DESTINATION ${CMAKE_INSTALL_BINDIR})
  foreach(room common dem analysis continuum)
    if(room STREQUAL "continuum" AND NOT GW_WITH_CONTINUUM)
      continue()
    endif()
    # The continuum's deal.II-facing internals stay private (design.md §2: deal.II behind a pimpl).
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${room}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grainwave/${room}
            FILES_MATCHING PATTERN "*.h"
            PATTERN "solver_impl.h" EXCLUDE PATTERN "column_space.h" EXCLUDE PATTERN "elastic_operator.h" EXCLUDE)
  endforeach()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/grainwave/scenes
          FILES_MATCHING PATTERN "*.toml")
  install(EXPORT grainwaveTargets NAMESPACE grainwave:: DESTINATION ${GW_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/grainwaveConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/grainwaveConfig.cmake INSTALL_DESTINATION ${GW_INSTALL_CMAKEDIR})
  # 0.x: a minor version may change the API.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/grainwaveConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/grainwaveConfig.cmake ${PROJECT_BINARY_DIR}/grainwaveConfigVersion.cmake
          DESTINATION ${GW_INSTALL_CMAKEDIR})
endfunction()
