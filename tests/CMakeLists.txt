include(GoogleTest)

# sphlcm_test(NAME src... [LABELS l...] [LIBS lib...]): one gtest executable.
function(sphlcm_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SPHLCM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SPHLCM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir sph node solver_node monitor_node logger_node dashboard_node launcher integration tools bench reliability docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST SPHLCM_SKIP_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()
