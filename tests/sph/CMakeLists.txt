sphlcm_test(test_sph_unit
  SOURCES test_kernel.cpp test_neighbor_grid.cpp test_exact.cpp test_profile.cpp
          test_config.cpp test_pair_terms.cpp test_lattice.cpp test_threads.cpp
  LIBS sph)
sphlcm_test(test_sph_channel SOURCES test_channel.cpp LIBS sph)
sphlcm_test(test_sph_validation SOURCES test_channel_validation.cpp test_lattice_validation.cpp
  LIBS sph LABELS validation)
