find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TILTROTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(tiltrotor_tests ${TILTROTOR_TEST_SOURCES})
target_link_libraries(tiltrotor_tests PRIVATE tiltrotor tiltrotor_warnings GTest::gtest GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(tiltrotor_tests PRIVATE
  TILTROTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TILTROTOR_CLI="$<TARGET_FILE:tiltrotor_cli>")
# Per test; scripts/sanitize.sh raises it (at ASan speed the controller benchmark takes ~15 min).
set(TILTROTOR_TEST_TIMEOUT 300 CACHE STRING "Seconds each unit test may take")
gtest_discover_tests(tiltrotor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${TILTROTOR_TEST_TIMEOUT})

# find_package(tiltrotor) works for a downstream project against the installed package.
add_test(NAME InstallConsumer.FindPackageBuildsAndRuns
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${PROJECT_BINARY_DIR}/consumer-test -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(InstallConsumer.FindPackageBuildsAndRuns PROPERTIES TIMEOUT 600)

# No include points up a layer (scripts/check-layers.py, docs/ARCHITECTURE.md); the fixture proves the
# check can fail (stdlib only: any python3 on PATH).
add_test(NAME Layers.NoIncludePointsUp COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers.py
                                               ${PROJECT_SOURCE_DIR})
add_test(NAME Layers.FixtureWithAnUpwardIncludeFails
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${CMAKE_CURRENT_SOURCE_DIR}/layers-fixture)
set_tests_properties(Layers.FixtureWithAnUpwardIncludeFails PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/model/upward.cpp:5: model \\(level 1\\) includes io \\(level 6\\)")
