cmake_minimum_required(VERSION 3.20)
project(kicklab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# the libraries can go into a shared module (the Python package)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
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
# the Python package (pyproject.toml, python/): the libraries and the pybind11 module only; no CLI,
# tests, benchmarks or fuzzers. The default build is unchanged.
option(KICKLAB_PYTHON "build the Python module (python/) instead of the CLI and the tests" OFF)
if(NOT KICKLAB_PYTHON)
  find_package(GTest REQUIRED)
endif()
find_package(MPI COMPONENTS CXX QUIET)

# Sanitizer build of everything (docs: tests/fuzz/README.md): ASan + UBSan, stopping at the first
# report, with clang's float-cast-overflow check (GCC's UBSan lacks it). KICKLAB_FUZZ also builds
# the libFuzzer targets in tests/fuzz (clang only) and instruments everything for coverage.
option(KICKLAB_SANITIZE "build with ASan + UBSan (clang: also float-cast-overflow)" OFF)
option(KICKLAB_FUZZ "build the libFuzzer targets in tests/fuzz (clang; implies KICKLAB_SANITIZE)" OFF)
if(KICKLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KICKLAB_FUZZ needs clang (CXX=clang++-14)")
  endif()
  set(KICKLAB_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(KICKLAB_SANITIZE)
  set(KICKLAB_SANITIZERS address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(KICKLAB_SANITIZERS ${KICKLAB_SANITIZERS},float-cast-overflow)
  endif()
  add_compile_options(-fsanitize=${KICKLAB_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${KICKLAB_SANITIZERS} -fno-sanitize-recover=all)
endif()

# everything includes from the repository root ("sim/world.h", "core/rng.h"): kicklab_core exports
# that include path and every library links it; only core's data lookup (and the tests) know
# where the source tree is
add_compile_definitions(KICKLAB_VERSION="${PROJECT_VERSION}")

enable_testing()
add_subdirectory(core)
add_subdirectory(robot_models)
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(render)
add_subdirectory(learning/protocols)
if(KICKLAB_PYTHON)
  add_subdirectory(python)
  return()
endif()
add_subdirectory(monitor)
add_subdirectory(tools)
add_subdirectory(tests)

# install: the binary, the data it finds at run time (core/data_path.h: <prefix>/share/kicklab has
# the source tree's layout), the libraries and their headers (include/kicklab/core/..., ...)
install(TARGETS kicklab RUNTIME DESTINATION bin)
install(TARGETS kicklab_core kicklab_mpi kicklab_robot_models kicklab_sim kicklab_learning kicklab_protocols
                kicklab_render kicklab_monitor ARCHIVE DESTINATION lib)
install(FILES robot_models/nao_type4.urdf DESTINATION share/kicklab/robot_models)
install(DIRECTORY robot_models/meshes robot_models/skills DESTINATION share/kicklab/robot_models)
install(DIRECTORY core learning robot_models sim render monitor DESTINATION include/kicklab
        FILES_MATCHING PATTERN "*.h" PATTERN "meshes" EXCLUDE PATTERN "skills" EXCLUDE)
if(KICKLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
