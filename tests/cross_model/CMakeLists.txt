# DEM vs lattice vs homogenization vs continuum on the same scene (design.md §5, label cross_model).
gw_add_test(cross_model_analysis LABEL cross_model
  SOURCES test_dem_lattice_dispersion.cpp test_hertz_lattice.cpp
  LIBS gw_dem gw_analysis gw_common)
# The DEM → run.h5 → stiffness bridge and the stiffness_from_fabric app end to end (issue 4).
gw_add_test(cross_model_stiffness LABEL cross_model
  SOURCES test_stiffness_dem_bridge.cpp test_stiffness_app.cpp
  LIBS gw_dem gw_analysis gw_common)
add_dependencies(cross_model_stiffness stiffness_from_fabric)
target_compile_definitions(cross_model_stiffness PRIVATE GW_STIFFNESS_EXE="$<TARGET_FILE:stiffness_from_fabric>")
# The speeds dem_run reports: an arrival before the wrap-around and the lattice's group velocity bound.
gw_add_test(cross_model_speeds LABEL cross_model
  SOURCES test_reported_speeds.cpp
  LIBS gw_common nlohmann_json::nlohmann_json)
add_dependencies(cross_model_speeds dem_run)
target_compile_definitions(cross_model_speeds PRIVATE GW_DEM_RUN_EXE="$<TARGET_FILE:dem_run>")
# The tools chained on one scene: DEM vs continuum arrival times and the report (issue 6); the tools under
# hostile input and failing I/O (test_tool_faults.cpp).
if(GW_WITH_CONTINUUM)
  gw_add_test(cross_model_chain LABEL cross_model
    SOURCES test_dem_continuum_arrivals.cpp test_wave_report.cpp test_random_column.cpp test_tool_faults.cpp
            test_tone_burst.cpp test_band_limited_speeds.cpp
    LIBS gw_analysis gw_common gw_hdf5)
  add_dependencies(cross_model_chain dem_run stiffness_from_fabric continuum_wave wave_report)
  target_compile_definitions(cross_model_chain PRIVATE GW_DEM_RUN_EXE="$<TARGET_FILE:dem_run>"
    GW_STIFFNESS_EXE="$<TARGET_FILE:stiffness_from_fabric>" GW_CONTINUUM_WAVE_EXE="$<TARGET_FILE:continuum_wave>"
    GW_WAVE_REPORT_EXE="$<TARGET_FILE:wave_report>")
endif()
# dem_run stopped (at a checkpoint, by a signal) and restarted: the uninterrupted run's file bit for bit.
gw_add_test(cross_model_restart LABEL cross_model
  SOURCES test_checkpoint_restart.cpp
  LIBS gw_hdf5 nlohmann_json::nlohmann_json)
add_dependencies(cross_model_restart dem_run)
target_compile_definitions(cross_model_restart PRIVATE GW_DEM_RUN_EXE="$<TARGET_FILE:dem_run>")
# dem_run's disk check of the snapshots, with the free space set by a preloaded statvfs().
add_library(free_space_shim MODULE free_space_shim.cpp)
target_link_libraries(free_space_shim PRIVATE ${CMAKE_DL_LIBS})
gw_add_test(cross_model_snapshot_disk LABEL cross_model
  SOURCES test_snapshot_disk.cpp
  LIBS gw_common gw_hdf5)
add_dependencies(cross_model_snapshot_disk dem_run free_space_shim)
target_compile_definitions(cross_model_snapshot_disk PRIVATE GW_DEM_RUN_EXE="$<TARGET_FILE:dem_run>"
  GW_FREE_SPACE_SHIM="$<TARGET_FILE:free_space_shim>")
# The particle snapshots' XDMF file read by the XDMF library that ParaView's readers use (Debian's libxdmf-dev,
# its OpenMPI build: the project's HDF5 flavour, design.md §7; scripts/setup.sh installs it).
find_path(GW_XDMF_INCLUDE_DIR XdmfReader.hpp)
find_library(GW_XDMF_LIBRARY Xdmf PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/xdmf/openmpi NO_DEFAULT_PATH)
find_library(GW_XDMF_CORE_LIBRARY XdmfCore PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/xdmf/openmpi NO_DEFAULT_PATH)
find_package(LibXml2)
if(GW_XDMF_INCLUDE_DIR AND GW_XDMF_LIBRARY AND GW_XDMF_CORE_LIBRARY AND LibXml2_FOUND)
  gw_add_test(cross_model_xdmf LABEL cross_model
    SOURCES test_xdmf_snapshots.cpp
    LIBS gw_common gw_hdf5 ${GW_XDMF_LIBRARY} ${GW_XDMF_CORE_LIBRARY} LibXml2::LibXml2)
  target_include_directories(cross_model_xdmf SYSTEM PRIVATE ${GW_XDMF_INCLUDE_DIR})
  add_dependencies(cross_model_xdmf dem_run)
  target_compile_definitions(cross_model_xdmf PRIVATE GW_DEM_RUN_EXE="$<TARGET_FILE:dem_run>")
else()
  message(WARNING "libxdmf-dev (XdmfReader.hpp, the OpenMPI libXdmf) or libxml2 not found: the XDMF snapshot test "
                  "cross_model_xdmf is not built (scripts/setup.sh installs them)")
endif()
# The prestressed relaxed tensor of a dem_run-prepared random packing against its lattice dynamics.
gw_add_test(cross_model_prestress LABEL cross_model
  SOURCES test_prestress_random.cpp test_hertz_random.cpp
  LIBS gw_analysis gw_common)
add_dependencies(cross_model_prestress dem_run)
target_compile_definitions(cross_model_prestress PRIVATE GW_DEM_RUN_EXE="$<TARGET_FILE:dem_run>")
