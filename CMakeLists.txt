cmake_minimum_required(VERSION 3.25)
project(tiltrotor VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Model, simulate, analyse and control tilt-rotor drones")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(TILTROTOR_NATIVE "Tune for the build machine (-march=native; then consumers of the package compile with it too). Off: portable binaries" OFF)
option(TILTROTOR_BUILD_TESTS "Build the test suite" ON)
option(TILTROTOR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TILTROTOR_BUILD_REPORT "Build `tiltrotor report` (HTML reports; needs Node.js and npm at build time)" ON)
option(TILTROTOR_BUILD_PYTHON "Build the tiltrotor Python module (pybind11, Debian's /usr/bin/python3)" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# Campaigns run on a TBB thread pool.
find_package(TBB REQUIRED)
# Control numerics: SLICOT (Riccati, staircase, pole placement) on LAPACK/BLAS; MAT-files via libmatio.
find_library(SLICOT_LIBRARY slicot REQUIRED)
find_package(LAPACK REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

add_library(tiltrotor_warnings INTERFACE)
target_compile_options(tiltrotor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion
                       # GCC turns the copy and zero loops of the runtime-sized input vectors (≤ 8
                       # doubles, InputVector) into memcpy/memset calls, which cost more than the loops:
                       # 7 % of an RK4 step (docs/PERFORMANCE.md). The project's own targets only.
                       -fno-tree-loop-distribute-patterns)
if(TILTROTOR_NATIVE)
  # GCC 12 reports spurious -Wmaybe-uninitialized inside its own avx512fintrin.h with -march=native.
  target_compile_options(tiltrotor_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

add_subdirectory(src)
add_subdirectory(apps)

if(TILTROTOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)  # after tests: the unit tests read an example's output
if(TILTROTOR_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(TILTROTOR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# ---- install + package export: find_package(tiltrotor) gives tiltrotor::tiltrotor ----
# study/distributed.hpp is the CLI's own tiltrotor_study_mpi (src/CMakeLists.txt), which is not installed.
install(DIRECTORY include/tiltrotor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN distributed.hpp EXCLUDE)
install(TARGETS tiltrotor EXPORT tiltrotorTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tiltrotor_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs DESTINATION ${CMAKE_INSTALL_DATADIR}/tiltrotor)
install(EXPORT tiltrotorTargets NAMESPACE tiltrotor::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tiltrotor)
set(TILTROTOR_INSTALL_CONFIG_DIR ${CMAKE_INSTALL_DATADIR}/tiltrotor/configs)
configure_package_config_file(cmake/tiltrotorConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tiltrotorConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tiltrotor
  PATH_VARS TILTROTOR_INSTALL_CONFIG_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tiltrotorConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tiltrotorConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tiltrotorConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tiltrotor)
