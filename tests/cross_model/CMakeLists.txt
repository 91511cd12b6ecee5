# DEM vs lattice vs homogenization vs continuum on the same scene (design.md §5, label cross_model).
gw_add_test(cross_model_analysis LABEL cross_model
  SOURCES test_dem_lattice_dispersion.cpp
  LIBS gw_dem gw_analysis gw_common)
# The DEM → run.h5 → stiffness bridge and the stiffness_from_fabric app end to end (issue 4).
gw_add_test(cross_model_stiffness LABEL cross_model
  SOURCES test_stiffness_dem_bridge.cpp test_stiffness_app.cpp
  LIBS gw_dem gw_analysis gw_common)
add_dependencies(cross_model_stiffness stiffness_from_fabric)
target_compile_definitions(cross_model_stiffness PRIVATE GW_STIFFNESS_EXE="$<TARGET_FILE:stiffness_from_fabric>")
