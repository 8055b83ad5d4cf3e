file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_monitor STATIC ${SOURCES})
find_package(ZLIB REQUIRED)
# sim for the recorded episodes it turns into logs, core for the atomic file writer
target_link_libraries(kicklab_monitor PUBLIC kicklab_sim kicklab_robot_models kicklab_core
  Eigen3::Eigen ZLIB::ZLIB)
