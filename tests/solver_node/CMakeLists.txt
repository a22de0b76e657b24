sphlcm_test(test_solver_node SOURCES test_solver_node.cpp LIBS solver_node_lib)
add_test(NAME solver_node_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh
         $<TARGET_FILE:solver_node> ${CMAKE_SOURCE_DIR})
set_tests_properties(solver_node_cli PROPERTIES LABELS unit)
