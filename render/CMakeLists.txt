file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_render STATIC ${SOURCES})
target_link_libraries(kicklab_render PUBLIC kicklab_robot_models Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PNG::PNG ${CMAKE_DL_LIBS})
