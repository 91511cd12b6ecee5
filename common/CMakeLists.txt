# gw_common: the small pieces every room may use (errors, Vec3, HDF5 wrapper, scene reader, provenance).
add_library(gw_common STATIC
  h5_file.cpp
  h5_read_driver.cpp
  h5_header_check.cpp
  scene.cpp
  provenance.cpp
  pulse.cpp
  temp_output.cpp
  step_count.cpp
  memory_limit.cpp
  stiffness_schema.cpp
  dataset_reads.cpp
  probe_schema.cpp
  fabric_schema.cpp
  continuum_schema.cpp
)
add_library(gw::common ALIAS gw_common)
add_library(grainwave::common ALIAS gw_common)
gw_library_interface(gw_common common)
target_compile_definitions(gw_common PRIVATE GW_GIT_DESCRIBE="${GW_GIT_DESCRIBE}"
                                             GW_VERSION="${PROJECT_VERSION}")
target_link_libraries(gw_common PRIVATE gw_hdf5 tomlplusplus::tomlplusplus PUBLIC $<BUILD_INTERFACE:gw_flags>)
