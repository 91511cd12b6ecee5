# Finds every third-party dependency once, with a clear message naming the Debian package
# to install when something is missing (scripts/setup.sh installs them all).
function(gw_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "grainwave: ${what} not found. Install the Debian package '${package}' "
                        "(or run scripts/setup.sh, which installs every missing package).")
  endif()
endfunction()

find_package(Threads REQUIRED)

find_package(Eigen3 3.3 QUIET NO_MODULE)
gw_require(Eigen3_FOUND "Eigen3" "libeigen3-dev")

find_package(PkgConfig QUIET)
gw_require(PKG_CONFIG_FOUND "pkg-config" "pkg-config")
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
gw_require(FFTW3_FOUND "FFTW3 (fftw3.pc)" "libfftw3-dev")

# HDF5: deal.II links Debian's OpenMPI flavour of libhdf5, so the whole project uses that one
# (design.md §7); a second libhdf5 in one executable is undefined behaviour waiting to happen.
set(GW_HDF5_ROOT /usr/lib/x86_64-linux-gnu/hdf5/openmpi)
find_path(GW_HDF5_INCLUDE_DIR hdf5.h PATHS /usr/include/hdf5/openmpi NO_DEFAULT_PATH)
find_library(GW_HDF5_LIBRARY hdf5 PATHS ${GW_HDF5_ROOT}/lib ${GW_HDF5_ROOT} NO_DEFAULT_PATH)
if(NOT GW_HDF5_INCLUDE_DIR OR NOT GW_HDF5_LIBRARY)
  set(GW_HDF5_OK FALSE)
else()
  set(GW_HDF5_OK TRUE)
endif()
gw_require(GW_HDF5_OK "HDF5 (OpenMPI flavour, /usr/include/hdf5/openmpi)" "libhdf5-openmpi-dev")
find_package(MPI QUIET COMPONENTS C)
gw_require(MPI_C_FOUND "MPI (needed by the OpenMPI flavour of HDF5)" "libopenmpi-dev")
add_library(gw_hdf5 INTERFACE)
target_include_directories(gw_hdf5 SYSTEM INTERFACE ${GW_HDF5_INCLUDE_DIR})
# MPI's usage requirements (mpi.h, which this flavour's hdf5.h includes) are for the sources that include
# hdf5.h; an installed grainwave links libhdf5 alone, which names its libmpi itself.
target_link_libraries(gw_hdf5 INTERFACE ${GW_HDF5_LIBRARY} $<BUILD_INTERFACE:MPI::MPI_C>)

find_package(tomlplusplus QUIET)
if(NOT tomlplusplus_FOUND)
  find_path(GW_TOMLPP_INCLUDE toml++/toml.h)
  if(GW_TOMLPP_INCLUDE)
    set(tomlplusplus_FOUND TRUE)
    add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
    target_include_directories(tomlplusplus::tomlplusplus INTERFACE ${GW_TOMLPP_INCLUDE})
  endif()
endif()
gw_require(tomlplusplus_FOUND "toml++" "libtomlplusplus-dev")

find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  find_path(GW_CLI11_INCLUDE CLI/CLI.hpp)
  if(GW_CLI11_INCLUDE)
    set(CLI11_FOUND TRUE)
    add_library(CLI11::CLI11 INTERFACE IMPORTED)
    target_include_directories(CLI11::CLI11 INTERFACE ${GW_CLI11_INCLUDE})
  endif()
endif()
gw_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(nlohmann_json 3 QUIET)
gw_require(nlohmann_json_FOUND "nlohmann-json" "nlohmann-json3-dev")

find_package(Catch2 2 QUIET)
gw_require(Catch2_FOUND "Catch2 v2" "catch2")

if(GW_WITH_CONTINUUM)
  find_package(deal.II 9.4 QUIET HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
  gw_require(deal.II_FOUND "deal.II >= 9.4" "libdeal.ii-dev")
endif()
