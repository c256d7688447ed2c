# libFuzzer target for the YAML loaders (issue 14 item 4), built by scripts/fuzz.sh with clang-14
# against an installed tiltrotor (the GCC build of the library). The loaders' own sources (src/io's
# YAML reading) are compiled again here with coverage, ASan and UBSan, so the fuzzer sees their
# branches and every memory or undefined-behaviour error in them; the rest comes from the library.
cmake_minimum_required(VERSION 3.25)
project(tiltrotor_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tiltrotor 0.1 REQUIRED)
set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_executable(fuzz_config fuzz_config.cpp
  ${SRC}/src/io/yaml_reader.cpp ${SRC}/src/io/config.cpp ${SRC}/src/io/control_config.cpp
  ${SRC}/src/io/reference_config.cpp ${SRC}/src/io/campaign_config.cpp)
target_include_directories(fuzz_config PRIVATE ${SRC}/include ${SRC}/src/io)
set(_sanitize -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(fuzz_config PRIVATE -O1 -g ${_sanitize})
target_link_options(fuzz_config PRIVATE ${_sanitize})
target_compile_definitions(fuzz_config PRIVATE TILTROTOR_SOURCE_DIR="${SRC}")
target_link_libraries(fuzz_config PRIVATE tiltrotor::tiltrotor)
