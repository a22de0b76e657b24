# Multi-process tests: each makes its own private network namespace (root).
foreach(t live_system late_joiner two_hosts cases)
  add_test(NAME integration_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration_${t} PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
