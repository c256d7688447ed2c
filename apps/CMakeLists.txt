file(GLOB TILTROTOR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(tiltrotor_cli tiltrotor.cpp ${TILTROTOR_CLI_SOURCES})
set_target_properties(tiltrotor_cli PROPERTIES OUTPUT_NAME tiltrotor RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# `mpirun -np N tiltrotor sweep ...` distributes runs over ranks (docs/sweep.md): tiltrotor_study_mpi
# (src/CMakeLists.txt) brings MPI, when CMake found it.
target_link_libraries(tiltrotor_cli PRIVATE tiltrotor_study_mpi tiltrotor CLI11::CLI11 tiltrotor_warnings)
# `tiltrotor report`: the web front-end (web/), bundled with npm + esbuild and compiled in.
if(TILTROTOR_BUILD_REPORT)
  include(${PROJECT_SOURCE_DIR}/cmake/ReportBundle.cmake)
  target_sources(tiltrotor_cli PRIVATE ${TILTROTOR_REPORT_BUNDLE_SOURCE})
  target_include_directories(tiltrotor_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/commands)
  target_compile_definitions(tiltrotor_cli PRIVATE TILTROTOR_HAVE_REPORT=1)
endif()
# `tiltrotor plot` runs the matplotlib script: from the install tree if present, else the source tree.
target_compile_definitions(tiltrotor_cli PRIVATE
  TILTROTOR_PLOT_SCRIPT_SOURCE="${PROJECT_SOURCE_DIR}/scripts/tiltrotor_plot.py"
  TILTROTOR_DATADIR_RELATIVE="${CMAKE_INSTALL_DATADIR}/tiltrotor")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/tiltrotor_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tiltrotor)
# The config files' JSON Schemas (docs/editors.md), written by the CLI itself after each link (from the
# loaders' key tables and the shipped vehicles), installed beside the configs.
add_custom_command(TARGET tiltrotor_cli POST_BUILD
  COMMAND $<TARGET_FILE:tiltrotor_cli> schema -q --vehicles ${PROJECT_SOURCE_DIR}/configs/vehicles
          -o ${PROJECT_BINARY_DIR}/schema
  COMMENT "tiltrotor schema -> build/schema/*.schema.json")
install(DIRECTORY ${PROJECT_BINARY_DIR}/schema DESTINATION ${CMAKE_INSTALL_DATADIR}/tiltrotor)
