cmake_minimum_required(VERSION 3.18)
project(attache VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ATTACHE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ATTACHE_BUILD_BENCH "Build the benchmarks in tests/bench" ON)
option(ATTACHE_BUILD_GUI "Build the Qt operator application" ON)
option(ATTACHE_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ATTACHE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AttacheHelpers)

# The repository root is the include root: #include "core/scene.h".
set(ATTACHE_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
# Executables and tests find bundled resources/scenes here unless ATTACHE_DATA_DIR overrides it.
add_compile_definitions(ATTACHE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

foreach(module core proximity planner ui app)
  add_subdirectory(${module})
endforeach()

if(ATTACHE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
