# Example programs: every examples/*.cpp is one executable (target example_<name>, binary <name>)
# linked against tiltrotor. Each takes an output directory as its first argument; ctest runs each
# one as a smoke test (Example.<name>), writing into the build tree.
file(GLOB TILTROTOR_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS TILTROTOR_EXAMPLE_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE tiltrotor tiltrotor_warnings)
  target_compile_definitions(example_${name} PRIVATE TILTROTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TILTROTOR_BUILD_TESTS)
    add_test(NAME Example.${name} COMMAND example_${name} ${CMAKE_CURRENT_BINARY_DIR}/${name}-output)
    set_tests_properties(Example.${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# tests/unit/sim/test_successive_linearization.cpp checks the CSVs of thesis_linearization against
# MODEL_SPEC §8's table, so the unit tests need its path (and a build of it).
if(TARGET tiltrotor_tests)
  target_compile_definitions(tiltrotor_tests PRIVATE
    TILTROTOR_EXAMPLE_THESIS_LINEARIZATION="$<TARGET_FILE:example_thesis_linearization>")
  add_dependencies(tiltrotor_tests example_thesis_linearization)
endif()
