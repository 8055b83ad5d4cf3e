# libFuzzer targets (KICKLAB_FUZZ=ON, clang): one per loader. scripts/fuzz.sh runs them; each also
# runs over its seed corpus once as a ctest, so a fixed finding stays fixed.
set(KICKLAB_TOOLS_READERS ${CMAKE_SOURCE_DIR}/tools/cli_util.cpp)
add_executable(fuzz_urdf fuzz_urdf.cpp)
target_link_libraries(fuzz_urdf PRIVATE kicklab_robot_models)
add_executable(fuzz_skill fuzz_skill.cpp)
target_link_libraries(fuzz_skill PRIVATE kicklab_sim)
add_executable(fuzz_table fuzz_table.cpp)
target_link_libraries(fuzz_table PRIVATE kicklab_protocols)
add_executable(fuzz_cli fuzz_cli.cpp ${KICKLAB_TOOLS_READERS})
target_link_libraries(fuzz_cli PRIVATE kicklab_protocols)
foreach(target fuzz_urdf fuzz_skill fuzz_table fuzz_cli)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME Fuzz.${target}.SeedCorpus
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --seeds-only ${CMAKE_BINARY_DIR} ${target})
  set_tests_properties(Fuzz.${target}.SeedCorpus PROPERTIES TIMEOUT 300)
endforeach()
