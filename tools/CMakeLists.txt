if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/make_meshes.cpp)
  add_executable(make_meshes make_meshes.cpp)
  target_link_libraries(make_meshes PRIVATE kicklab_robot_models)
  target_compile_definitions(make_meshes PRIVATE KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SOURCES EXCLUDE REGEX ".*/make_meshes\\.cpp$")
if(NOT SOURCES)
  return()
endif()
add_executable(kicklab ${SOURCES})
target_link_libraries(kicklab PRIVATE kicklab_protocols kicklab_sim kicklab_learning kicklab_render
  kicklab_monitor kicklab_mpi kicklab_core nlohmann_json::nlohmann_json
  ${CMAKE_DL_LIBS})
# osmesa_lazy.cpp defines the GL entry points the renderer uses, so --as-needed drops libOSMesa (and
# the libLLVM it loads) from the binary's needed libraries; it is dlopened when something renders
target_link_options(kicklab PRIVATE LINKER:--as-needed)
