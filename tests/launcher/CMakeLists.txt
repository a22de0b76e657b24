sphlcm_test(test_launcher
  SOURCES test_launch_file.cpp test_supervise.cpp
  LIBS launcher_lib)
add_dependencies(test_launcher sph_launch)

# A node that reports READY, kept out of build/bin.
add_executable(launch_test_ready_node ready_node.cpp)
target_link_libraries(launch_test_ready_node PRIVATE node_runtime)
set_target_properties(launch_test_ready_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

sphlcm_test(test_launcher_isolate SOURCES test_isolate.cpp LIBS launcher_lib LABELS integration)
target_compile_definitions(test_launcher_isolate PRIVATE
  LAUNCH_TEST_READY_NODE="$<TARGET_FILE:launch_test_ready_node>")
add_dependencies(test_launcher_isolate sph_launch launch_test_ready_node)
