# The Python package's extension module, kicklab._core (pybind11), and the data it carries: built by
# scikit-build-core from pyproject.toml with -DKICKLAB_PYTHON=ON (the top-level CMakeLists.txt then
# builds the libraries position-independent and skips the CLI and the tests).
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core MODULE src/module.cpp)
target_link_libraries(_core PRIVATE kicklab_protocols kicklab_sim kicklab_learning kicklab_render
  kicklab_core nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_link_options(_core PRIVATE LINKER:--as-needed)
install(TARGETS _core LIBRARY DESTINATION kicklab)

# data: the robot, its meshes and the skills, laid out as in the source tree, in kicklab_data/
# beside the module, where core's run-time lookup (core/data_path.h) finds it
install(FILES ${PROJECT_SOURCE_DIR}/robot_models/nao_type4.urdf
        DESTINATION kicklab/kicklab_data/robot_models)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robot_models/meshes
        DESTINATION kicklab/kicklab_data/robot_models)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robot_models/skills
        DESTINATION kicklab/kicklab_data/robot_models FILES_MATCHING PATTERN "*.skl")
