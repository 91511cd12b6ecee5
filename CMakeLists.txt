cmake_minimum_required(VERSION 3.25)
project(grainwave VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GW_WERROR "Treat warnings as errors (on in CI)" OFF)
option(GW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GW_WITH_CONTINUUM "Build the deal.II continuum solver" ON)
option(GW_BUILD_BENCH "Build the benchmarks in tests/bench (label bench)" OFF)
option(GW_BUILD_FUZZERS "Build the libFuzzer binaries of tests/fuzz (clang; implies GW_SANITIZE, docs/fuzzing.md)" OFF)
if(GW_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GW_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (Debian package 'clang')")
  endif()
  set(GW_SANITIZE ON)
endif()

# One interface target carries the project's warning/sanitizer flags; every target links it.
add_library(gw_flags INTERFACE)
target_compile_options(gw_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(GW_WERROR)
  target_compile_options(gw_flags INTERFACE -Werror)
endif()
if(GW_SANITIZE)
  target_compile_options(gw_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
  target_link_options(gw_flags INTERFACE -fsanitize=address,undefined)
  # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ (std::regex, std::function)
  # once ASan instruments the code; the warning stays on (and an error in CI) in the normal build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(gw_flags INTERFACE -Wno-maybe-uninitialized)
  endif()
  if(GW_BUILD_FUZZERS)
    # Coverage instrumentation for libFuzzer in every library; only the fuzz binaries link its main.
    target_compile_options(gw_flags INTERFACE -fsanitize=fuzzer-no-link)
  endif()
  # The deal.II solver is not part of the sanitizer tiers (deal.II itself is not instrumented).
  set(GW_WITH_CONTINUUM OFF)
endif()

include(cmake/GrainwaveDeps.cmake)
include(cmake/GrainwaveInstall.cmake)

execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GW_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GW_GIT_DESCRIBE)
  set(GW_GIT_DESCRIBE "unknown")
endif()

add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(analysis)
if(GW_WITH_CONTINUUM)
  add_subdirectory(continuum)
endif()
add_subdirectory(apps)
gw_install()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
