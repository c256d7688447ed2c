file(GLOB TILTROTOR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(tiltrotor_cli tiltrotor.cpp ${TILTROTOR_CLI_SOURCES})
set_target_properties(tiltrotor_cli PROPERTIES OUTPUT_NAME tiltrotor RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(tiltrotor_cli PRIVATE tiltrotor CLI11::CLI11 tiltrotor_warnings)
