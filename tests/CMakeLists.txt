include(GoogleTest)
# one test binary per source folder, linked only to that folder's library, so a broken area is easy
# to spot and each area builds and runs alone
set(core_LIBS kicklab_core)
set(robot_models_LIBS kicklab_robot_models)
set(sim_LIBS kicklab_sim)
set(learning_LIBS kicklab_learning)
set(render_LIBS kicklab_render)
set(monitor_LIBS kicklab_monitor)
set(protocols_LIBS kicklab_protocols)
set(protocols_DIR learning/protocols)
set(tools_LIBS kicklab_sim kicklab_render kicklab_monitor)
foreach(area core robot_models sim learning protocols render monitor tools)
  if(NOT DEFINED ${area}_DIR)
    set(${area}_DIR ${area})
  endif()
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${${area}_DIR}/*_test.cpp)
  # learning's own tests, not the protocols' in learning/protocols (their own binary)
  if(area STREQUAL "learning")
    list(FILTER TEST_SOURCES EXCLUDE REGEX ".*/learning/protocols/.*")
  endif()
  if(TEST_SOURCES)
    add_executable(${area}_tests ${TEST_SOURCES})
    target_link_libraries(${area}_tests PRIVATE ${${area}_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${area}_tests PRIVATE
      KICKLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(area STREQUAL "tools")
      if(TARGET kicklab)
        add_dependencies(${area}_tests kicklab)
      endif()
      target_compile_definitions(${area}_tests PRIVATE KICKLAB_BINARY="$<TARGET_FILE:kicklab>")
    endif()
    gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# issues 7 and 16: small MPI jobs (mpirun -np 2), 14-point style and attacking half, must write the
# same policy tables, byte for byte, as single-process --jobs 2 runs; only when kicklab links MPI and
# an mpirun/mpiexec was found
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND TARGET kicklab)
  add_test(NAME MpiTest.Phase2TableMatchesSingleProcess
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/mpi_phase2_test.sh $<TARGET_FILE:kicklab>
                   ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/data/golden/kick_stand.json)
  # two ranks or two workers at a time: ctest -j counts it as two; 77: mpirun cannot start here
  set_tests_properties(MpiTest.Phase2TableMatchesSingleProcess PROPERTIES
                       TIMEOUT 300 PROCESSORS 2 SKIP_RETURN_CODE 77)
endif()

# issue 13: install into a temporary prefix, move it, run `kicklab kick` from there (install_test.sh)
if(TARGET kicklab)
  add_test(NAME InstallTest.KickRunsFromAMovedPrefix
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(InstallTest.KickRunsFromAMovedPrefix PROPERTIES TIMEOUT 300)
endif()
