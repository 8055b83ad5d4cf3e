# the foundation every other library builds on; it knows no robot and no learner
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SOURCES EXCLUDE REGEX ".*/mpi_runner\\.cpp$")
add_library(kicklab_core STATIC ${SOURCES})
# everything includes from the repository root ("core/rng.h", "sim/world.h"): this is the one
# place that says so, and every library links kicklab_core
target_include_directories(kicklab_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/kicklab>)
target_compile_definitions(kicklab_core PRIVATE
  KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KICKLAB_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/kicklab")
target_link_libraries(kicklab_core PUBLIC nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})

# RunUnits over MPI ranks (mpi_runner.h), apart from kicklab_core so that linking core (the Python
# module does) never pulls in MPI; without MPI it is the single-process fallback
add_library(kicklab_mpi STATIC mpi_runner.cpp)
target_link_libraries(kicklab_mpi PUBLIC kicklab_core)
if(MPI_CXX_FOUND)
  target_link_libraries(kicklab_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(kicklab_mpi PRIVATE KICKLAB_WITH_MPI=1)
endif()
