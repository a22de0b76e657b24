add_library(sph
  config_schema.cpp config.cpp neighbor_grid.cpp cell_reorder.cpp forces.cpp exact.cpp profile.cpp
  cases.cpp diagnostics.cpp integrator.cpp simulation.cpp lattice_flow.cpp)
target_include_directories(sph PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sph PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX)
