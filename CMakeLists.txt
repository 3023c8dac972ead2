cmake_minimum_required(VERSION 3.25)
project(gaitsweep VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GAITSWEEP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GAITSWEEP_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(PkgConfig REQUIRED)
# Double-precision Bullet, as PyBullet uses; cflags carry -DBT_USE_DOUBLE_PRECISION.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 QUIET)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

# Where the shipped data (model, presets) live in the source tree; the binary embeds what it needs.
set(GAITSWEEP_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(gaits)
add_subdirectory(sim)
add_subdirectory(engine)
add_subdirectory(search)
add_subdirectory(reports)
add_subdirectory(engine/cli)

if(GAITSWEEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
