file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_sim STATIC ${SOURCES})
# the physics knows no learner: core and the robot only
target_link_libraries(kicklab_sim PUBLIC kicklab_robot_models kicklab_core Eigen3::Eigen PRIVATE PkgConfig::ODE)
