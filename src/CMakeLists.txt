file(GLOB_RECURSE TILTROTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# study/distributed.cpp (MPI) is the target tiltrotor_study_mpi below, not this library's.
list(REMOVE_ITEM TILTROTOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/study/distributed.cpp)
add_library(tiltrotor ${TILTROTOR_SOURCES})
# Constrained optimisation: Ipopt from Debian's coinor-libipopt-dev (3.11, MUMPS), for
# analysis/nlp.cpp only (no public header includes it). Link libipopt.so alone, not pkg-config's
# static-link list: that list puts libdmumps_seq on every executable's link line, and its MPI stubs
# (MPI_Init, MPI_Comm_rank, ...) then shadowed OpenMPI's in `tiltrotor sweep` under mpirun.
# libipopt.so.1 loads MUMPS itself, after the executable's own libraries.
pkg_check_modules(IPOPT REQUIRED ipopt)
find_library(IPOPT_LIBRARY NAMES ipopt HINTS ${IPOPT_LIBRARY_DIRS} REQUIRED)
list(TRANSFORM IPOPT_INCLUDE_DIRS PREPEND "-isystem" OUTPUT_VARIABLE _ipopt_includes)  # joined: one token each
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/analysis/nlp.cpp PROPERTIES
  COMPILE_OPTIONS "${_ipopt_includes};${IPOPT_CFLAGS_OTHER}")
# nlp.cpp replaces MUMPS 5.5's per-call save-size estimate (see there) only when the MUMPS that Ipopt
# loads is 5.5.x (Debian 12: libdmumps_seq-5.5.so), the version whose routine it was checked against.
find_file(_dmumps_header dmumps_c.h PATHS ${IPOPT_INCLUDE_DIRS} PATH_SUFFIXES mumps-seq mumps)
set(_mumps_version "")
if(_dmumps_header)
  file(STRINGS "${_dmumps_header}" _mumps_version REGEX "^#define MUMPS_VERSION \"")
  string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _mumps_version "${_mumps_version}")
endif()
if(_mumps_version MATCHES "^5\\.5\\.")
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/analysis/nlp.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               TILTROTOR_MUMPS_SKIP_SAVE_SIZE)
  message(STATUS "MUMPS ${_mumps_version}: its per-call save-size estimate is skipped (analysis/nlp.cpp)")
else()
  message(STATUS "MUMPS '${_mumps_version}' (${_dmumps_header}): not 5.5.x, its save-size estimate is kept")
endif()
# The build's identity (io/provenance.cpp; BuildId() is campaign.json's "build", so sweep-merge refuses
# shards of two builds): version, compiler, build type, -march=native or not, and the git commit at configure time.
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --short=12 HEAD OUTPUT_VARIABLE _git_commit
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _git_commit)
  set(_git_commit "no-git")
else()
  # Configure again when HEAD moves (a commit, a checkout), so the id names the commit that is built.
  execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --absolute-git-dir --symbolic-full-name HEAD
                  --path-format=absolute --git-common-dir
                  OUTPUT_VARIABLE _git_paths OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  string(REPLACE "\n" ";" _git_paths "${_git_paths}")
  list(LENGTH _git_paths _n)
  if(_n EQUAL 3)
    list(GET _git_paths 0 _git_dir)
    list(GET _git_paths 1 _git_ref)
    list(GET _git_paths 2 _git_common)
    foreach(_f "${_git_dir}/HEAD" "${_git_common}/${_git_ref}" "${_git_common}/packed-refs")
      if(EXISTS "${_f}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_f}")
      endif()
    endforeach()
  endif()
endif()
if(TILTROTOR_NATIVE)
  set(_march "native")
else()
  set(_march "generic")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "TILTROTOR_BUILD_ID=\"tiltrotor ${PROJECT_VERSION} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${_march} ${_git_commit}\";TILTROTOR_VERSION=\"${PROJECT_VERSION}\";TILTROTOR_GIT_COMMIT=\"${_git_commit}\"")
add_library(tiltrotor::tiltrotor ALIAS tiltrotor)
target_include_directories(tiltrotor PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Third-party headers are SYSTEM includes (Eigen triggers spurious GCC 12 warnings otherwise).
target_link_libraries(tiltrotor PUBLIC Eigen3::Eigen Boost::headers yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE ${SLICOT_LIBRARY} LAPACK::LAPACK TBB::tbb PkgConfig::MATIO ${IPOPT_LIBRARY} $<BUILD_INTERFACE:tiltrotor_warnings>)
set_target_properties(tiltrotor PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Eigen's fixed-size types change layout with the SIMD level, so everything that includes tiltrotor
# headers must be compiled with the same -march: the flag is PUBLIC and exported to consumers.
if(TILTROTOR_NATIVE)
  target_compile_options(tiltrotor PUBLIC -march=native)
endif()

# tiltrotor_study_mpi: a campaign's runs over MPI ranks (study/distributed.hpp: the session, rank 0's
# master, the workers), linked by the CLI only, so that the tiltrotor library and the Python module
# built from it never link MPI. Optional: without MPI (CMake finds none) a session is one rank.
# Static and not installed. MPI reaches the CLI's link line through this target only, as a direct
# dependency; MUMPS, with its MPI stubs, is no direct dependency of anything (libipopt.so loads it,
# see the Ipopt comment above), so OpenMPI's MPI_Init is the one bound under mpirun.
add_library(tiltrotor_study_mpi STATIC study/distributed.cpp)
target_link_libraries(tiltrotor_study_mpi PUBLIC tiltrotor PRIVATE tiltrotor_warnings)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(tiltrotor_study_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tiltrotor_study_mpi PRIVATE TILTROTOR_HAVE_MPI=1)
endif()
