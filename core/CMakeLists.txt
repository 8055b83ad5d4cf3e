# the foundation every other library builds on; it knows no robot and no learner
add_library(kicklab_core STATIC data_path.cpp error.cpp number_list.cpp progress.cpp)
target_include_directories(kicklab_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/kicklab>)
target_compile_definitions(kicklab_core PRIVATE
  KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KICKLAB_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/kicklab")
target_link_libraries(kicklab_core PRIVATE ${CMAKE_DL_LIBS})
