# The installed package as another project sees it (label install): `cmake --install` of this build
# into a scratch prefix, a consumer project (consumer/) configured with find_package(grainwave), built
# and run. Not in sanitizer builds: the installed libraries would need the sanitizer runtime, which
# the package does not export.
if(NOT GW_SANITIZE)
  add_test(NAME install:find_package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                   -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer_build
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(install:find_package_consumer PROPERTIES LABELS install TIMEOUT 600)
endif()
