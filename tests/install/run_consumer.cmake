# Installs the build tree BUILD into PREFIX, configures and builds the consumer project against it,
# and runs it on a shipped scene of the installed tree. Any failing step fails the test.
#   cmake -DBUILD=... -DPREFIX=... -DCONSUMER_SOURCE=... -DCONSUMER_BUILD=... -P run_consumer.cmake
file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
function(run)
  string(TIMESTAMP t "%H:%M:%S")
  message(STATUS "${t} ${ARGV0} ${ARGV1} ${ARGV2}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX})
foreach(f bin/dem_run bin/stiffness_from_fabric bin/wave_report bin/wave_report_plot.py
          include/grainwave/dem/engine.h lib/cmake/grainwave/grainwaveConfig.cmake
          share/grainwave/scenes/seed_fig4_periodic.toml)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
# No optimisation for the one consumer source: its work runs in the installed (optimised) libraries.
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G Ninja -DCMAKE_BUILD_TYPE=
    -DCMAKE_PREFIX_PATH=${PREFIX})
run(${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
run(${CONSUMER_BUILD}/consumer ${PREFIX}/share/grainwave/scenes/seed_fig4_periodic.toml)
# The installed tool runs from the installed tree too.
run(${PREFIX}/bin/dem_run --help)
