# A downstream project that uses an installed tiltrotor through find_package (README's CMake snippet).
cmake_minimum_required(VERSION 3.25)
project(tiltrotor_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tiltrotor 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tiltrotor::tiltrotor)
target_compile_definitions(consumer PRIVATE TILTROTOR_CONFIG_DIR="${tiltrotor_CONFIG_DIR}")
