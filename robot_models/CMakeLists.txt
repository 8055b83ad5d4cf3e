file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_robot_models STATIC ${SOURCES})
target_link_libraries(kicklab_robot_models PUBLIC kicklab_core Eigen3::Eigen
  PRIVATE ${urdfdom_LIBRARIES} assimp::assimp PkgConfig::TINYXML2)
target_include_directories(kicklab_robot_models PRIVATE ${urdfdom_INCLUDE_DIRS})
