# Fuzzing (docs/fuzzing.md). The entry functions (fuzz_targets.cpp) form a library that both the
# libFuzzer binaries (GW_BUILD_FUZZERS=ON, clang only) and fuzz_replay link. fuzz_replay is part of the
# default run (label unit): it feeds the seed corpus and every crash input kept under crashes/ to the
# same functions, without libFuzzer. continuum_wave's scene and stiffness.h5 reader (column_setup.cpp,
# voigt_stiffness.cpp) hold no deal.II code and are compiled in directly, so the targets need no deal.II.
add_library(gw_fuzz_targets STATIC fuzz_targets.cpp
  ${PROJECT_SOURCE_DIR}/continuum/column_setup.cpp ${PROJECT_SOURCE_DIR}/continuum/voigt_stiffness.cpp)
target_include_directories(gw_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gw_fuzz_targets PUBLIC gw_dem gw_analysis gw_common gw_flags PRIVATE gw_hdf5)

set(GW_FUZZ_TARGETS scene run_h5 stiffness_h5 continuum_h5)

# continuum_wave's scene checks, testable without deal.II through the same deal.II-free sources.
gw_add_test(unit_column_limits LABEL unit SOURCES test_column_limits.cpp LIBS gw_fuzz_targets)

add_executable(fuzz_replay fuzz_replay.cpp)
target_link_libraries(fuzz_replay PRIVATE gw_fuzz_targets)
foreach(t ${GW_FUZZ_TARGETS})
  add_test(NAME fuzz_replay:${t}
           COMMAND fuzz_replay ${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${t})
  # Under the sanitizers (GW_SANITIZE), the replay uses the fuzz runs' options (docs/fuzzing.md): libhdf5's own
  # faults on corrupt files are not the project's.
  set_tests_properties(fuzz_replay:${t} PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT
    "ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=2048;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()

if(GW_BUILD_FUZZERS)
  foreach(t ${GW_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_main.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE GW_FUZZ_ENTRY=gw::fuzz::${t})
    target_link_libraries(fuzz_${t} PRIVATE gw_fuzz_targets)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
