cmake_minimum_required(VERSION 3.20)
project(kicklab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# determinism: no fused multiply-add contraction, so results do not depend on the compiler's choice
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(GTest REQUIRED)
find_package(MPI COMPONENTS CXX QUIET)

# everything includes from the repository root: "sim/world.h", "learning/q_table.h"
include_directories(${CMAKE_SOURCE_DIR})
add_compile_definitions(KICKLAB_VERSION="${PROJECT_VERSION}"
                        KICKLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

enable_testing()
add_subdirectory(robot_models)
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(render)
add_subdirectory(monitor)
add_subdirectory(tools)
add_subdirectory(tests)
