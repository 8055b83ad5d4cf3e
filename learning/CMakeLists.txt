file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kicklab_learning STATIC ${SOURCES})
target_link_libraries(kicklab_learning PUBLIC kicklab_core nlohmann_json::nlohmann_json Eigen3::Eigen)
