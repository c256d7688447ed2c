# SPDX-License-Identifier: GPL-3.0-or-later
# The `tiltrotor` Python module (pybind11 + numpy, Debian's /usr/bin/python3; docs/python.md).
# The module is written to build/python/ so tests and users can `PYTHONPATH=build/python python3`.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's Python is the one with python3-numpy, python3-pybind11 and python3-pytest (a python3
  # earlier on PATH, e.g. a pyenv build, has none of them).
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no LTO (a long serial link on a busy machine, for no measurable gain here).
pybind11_add_module(tiltrotor_python MODULE NO_EXTRAS tiltrotor_module.cpp model_binding.cpp sim_binding.cpp
                    analysis_binding.cpp control_binding.cpp vec_env_binding.cpp action_map.cpp gym_registration.cpp)
set_target_properties(tiltrotor_python PROPERTIES OUTPUT_NAME tiltrotor
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(tiltrotor_python PRIVATE tiltrotor tiltrotor_warnings)
target_compile_definitions(tiltrotor_python PRIVATE TILTROTOR_SOURCE_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
# Type stubs (tiltrotor.pyi) beside the module, generated from the module's own signatures.
add_custom_command(TARGET tiltrotor_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stubgen.py ${PROJECT_BINARY_DIR}/python/tiltrotor.pyi
  COMMENT "Type stubs: python/tiltrotor.pyi" VERBATIM)

# Relative to the install prefix: `--prefix /usr` puts it on Debian's path (/usr/lib/python3/dist-packages);
# for another prefix add PREFIX/lib/python3/dist-packages to PYTHONPATH, or set this to an absolute path.
set(TILTROTOR_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the tiltrotor Python module (relative to the prefix, or absolute)")
install(TARGETS tiltrotor_python LIBRARY DESTINATION ${TILTROTOR_PYTHON_INSTALL_DIR})
install(FILES ${PROJECT_BINARY_DIR}/python/tiltrotor.pyi DESTINATION ${TILTROTOR_PYTHON_INSTALL_DIR})

if(TILTROTOR_BUILD_TESTS)
  # One ctest per pytest file (Python.test_module, ...), so `ctest -j2` runs them side by side.
  file(GLOB TILTROTOR_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS TILTROTOR_PYTHON_TESTS)
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME Python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(Python.${name} PROPERTIES TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TILTROTOR_CLI=$<TARGET_FILE:tiltrotor_cli>;TILTROTOR_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  endforeach()
endif()
