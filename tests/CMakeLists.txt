# Test tiers are CTest labels (design.md §5): unit, verification, cross_model, regression, bench.
# gw_add_test(<exe> LABEL <tier> SOURCES ... LIBS ...) builds one Catch2 executable per tier and room.
include(Catch)

function(gw_add_test exe)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${exe} ${T_SOURCES})
  target_link_libraries(${exe} PRIVATE Catch2::Catch2WithMain gw_flags ${T_LIBS})
  target_compile_definitions(${exe} PRIVATE GW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${exe} TEST_PREFIX "${exe}:" PROPERTIES LABELS ${T_LABEL}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(verification)
add_subdirectory(cross_model)
add_subdirectory(install)
add_subdirectory(fuzz)
if(GW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# CTest splits discovered test names at ';' (it is its list separator), and the pieces match no Catch2 test:
# such a case would silently never run. Refuse them at configure time.
file(GLOB_RECURSE GW_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${GW_TEST_SOURCES})
  file(STRINGS ${src} bad REGEX "TEST_CASE\\(\"[^\"]*\;")
  if(bad)
    message(FATAL_ERROR "${src}: a TEST_CASE name contains ';', which CTest splits: ${bad}")
  endif()
endforeach()
