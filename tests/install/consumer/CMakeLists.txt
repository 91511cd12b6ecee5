# A project outside grainwave that uses its installed package: configured and built against an
# installed tree by tests/install (run_consumer.cmake), then run.
cmake_minimum_required(VERSION 3.25)
project(grainwave_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(grainwave 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE grainwave::dem grainwave::analysis)
if(grainwave_HAS_CONTINUUM)
  target_link_libraries(consumer PRIVATE grainwave::continuum)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_CONTINUUM=1)
endif()
