# the paper's experiments as a library over learning and sim (docs/architecture.md)
add_library(kicklab_protocols STATIC
  angle_bound.cpp chains.cpp confirm.cpp field_eval.cpp greedy_check.cpp kick_mdp.cpp phase1.cpp phase2.cpp policy_file.cpp regress.cpp
  stand.cpp table3.cpp table3_points.cpp table_header.cpp)
target_link_libraries(kicklab_protocols PUBLIC kicklab_sim kicklab_learning kicklab_core
  nlohmann_json::nlohmann_json Eigen3::Eigen)
