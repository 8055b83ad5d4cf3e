file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_sim STATIC ${SOURCES})
target_link_libraries(kicklab_sim PUBLIC kicklab_robot_models kicklab_learning Eigen3::Eigen PRIVATE PkgConfig::ODE)
