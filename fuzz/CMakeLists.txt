# libFuzzer target over every decode path (fuzz_decode.cpp). Needs clang++
# (libFuzzer ships with it); without clang++ nothing here is built.
find_program(SPHLCM_CLANGXX clang++)
add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE sphlcm_lcmtypes)
if(NOT SPHLCM_CLANGXX)
  message(STATUS "fuzz: clang++ not found, fuzz_decode not built")
  return()
endif()

set(fuzzer ${CMAKE_BINARY_DIR}/bin/fuzz_decode)
# The case units the config links (sph/CMakeLists.txt's sph_config) need Eigen's headers.
get_target_property(SPHLCM_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(fuzz_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_decode.cpp
  ${CMAKE_SOURCE_DIR}/node/safe_decode.cpp
  ${CMAKE_SOURCE_DIR}/node/snapshot_assembler.cpp
  ${CMAKE_SOURCE_DIR}/sph/config.cpp
  ${CMAKE_SOURCE_DIR}/sph/exact.cpp
  ${CMAKE_SOURCE_DIR}/sph/profile.cpp
  ${CMAKE_SOURCE_DIR}/sph/lattice_flow.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/registry.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/channel.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/poiseuille.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/couette.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/cylinder_lattice.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/taylor_green.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/cavity.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/custom.cpp
  ${CMAKE_SOURCE_DIR}/sph/cases/custom_config.cpp
  ${CMAKE_SOURCE_DIR}/schema/config_error.cpp
  ${CMAKE_SOURCE_DIR}/schema/strict_yaml.cpp
  ${CMAKE_SOURCE_DIR}/schema/fields.cpp
  ${CMAKE_SOURCE_DIR}/schema/overrides.cpp
  ${CMAKE_SOURCE_DIR}/schema/limits.cpp)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${SPHLCM_CLANGXX} -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -std=c++17 -O1 -g
          -I${CMAKE_SOURCE_DIR} -I${CMAKE_BINARY_DIR}/generated/lcmtypes -I${CMAKE_BINARY_DIR}/generated
          -I${LCM_INCLUDE_DIR} -I${SPHLCM_EIGEN_INCLUDE}
          ${fuzz_sources} -lyaml-cpp ${LCM_LIBRARY} -o ${fuzzer}
  DEPENDS ${fuzz_sources} ${CMAKE_SOURCE_DIR}/node/safe_decode.hpp ${CMAKE_SOURCE_DIR}/sph/config.hpp
          ${CMAKE_SOURCE_DIR}/schema/fields.hpp ${CMAKE_SOURCE_DIR}/schema/strict_yaml.hpp sphlcm_lcmtypes_gen
  COMMENT "clang++ -fsanitize=fuzzer fuzz_decode"
  VERBATIM)
add_custom_target(fuzz_decode ALL DEPENDS ${fuzzer})

# Bounded run (label fuzz; part of ./scripts/test, which excludes only validation).
# SPHLCM_FUZZ_SECONDS sets the length.
# The top level calls enable_testing() after the optional folders.
enable_testing()
set(SPHLCM_FUZZ_SECONDS 20 CACHE STRING "seconds the fuzz test runs fuzz_decode")
add_test(NAME fuzz_decode
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${fuzzer} $<TARGET_FILE:fuzz_make_corpus>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work ${SPHLCM_FUZZ_SECONDS})
set_tests_properties(fuzz_decode PROPERTIES LABELS fuzz TIMEOUT 120)
