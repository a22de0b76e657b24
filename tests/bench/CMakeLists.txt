# sph_bench's tables (with --phases) on a tiny channel, and its errors on bad input.
add_test(NAME bench_sph_bench_tables
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sph_bench_tables.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(bench_sph_bench_tables PROPERTIES LABELS unit TIMEOUT 120)
