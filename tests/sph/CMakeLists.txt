sphlcm_test(test_sph_unit
  SOURCES test_kernel.cpp test_neighbor_grid.cpp test_exact.cpp test_profile.cpp
          test_config.cpp test_pair_terms.cpp test_lattice.cpp test_threads.cpp
          test_cell_reorder.cpp test_taylor_green.cpp test_cavity.cpp test_transport_velocity.cpp
          test_custom.cpp test_stokes_cavity.cpp test_implicit_viscosity.cpp test_gradient_correction.cpp
          test_simd.cpp test_parallel.cpp test_residual_steps.cpp
  LIBS sph sph_reference)
sphlcm_test(test_sph_channel SOURCES test_channel.cpp LIBS sph)
sphlcm_test(test_sph_validation SOURCES test_channel_validation.cpp test_lattice_validation.cpp
  test_cavity_validation.cpp test_taylor_green_validation.cpp test_implicit_viscosity_validation.cpp
  LIBS sph LABELS validation)
# GCC 12's own AVX-512 intrinsic headers (reached through Eigen's reductions
# with -march=native) trip a false -Wmaybe-uninitialized on their `__Y = __Y`
# idiom in these files.
set_source_files_properties(test_pair_terms.cpp test_transport_velocity.cpp test_taylor_green.cpp
  test_implicit_viscosity.cpp test_gradient_correction.cpp test_residual_steps.cpp
  PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# Its own binary: it replaces glibc's allocation functions to count them.
sphlcm_test(test_sph_no_allocation SOURCES test_no_allocation.cpp LIBS sph)
