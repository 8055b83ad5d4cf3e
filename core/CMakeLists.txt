# the foundation every other library builds on; it knows no robot and no learner
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_core STATIC ${SOURCES})
# everything includes from the repository root ("core/rng.h", "sim/world.h"): this is the one
# place that says so, and every library links kicklab_core
target_include_directories(kicklab_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/kicklab>)
target_compile_definitions(kicklab_core PRIVATE
  KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KICKLAB_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/kicklab")
target_link_libraries(kicklab_core PUBLIC nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})
