file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_render STATIC ${SOURCES})
# kicklab_learning for its atomic file writer and the MPI write gate (WritePng)
target_link_libraries(kicklab_render PUBLIC kicklab_robot_models Eigen3::Eigen
  PRIVATE kicklab_learning PkgConfig::OSMESA PNG::PNG)
