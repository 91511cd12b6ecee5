# Benchmarks: built with -DGW_BUILD_BENCH=ON, registered with label `bench` (excluded from the default
# test command by `-LE bench`). Figures go to docs/benchmarks.md.
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE gw_dem gw_flags)
add_test(NAME bench_dem COMMAND bench_dem 10000 5)
set_tests_properties(bench_dem PROPERTIES LABELS bench)
