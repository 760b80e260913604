# rotorwake::solver — the free-vortex wake physics. Depends only on rotorwake::common and on
# nothing that touches files, YAML, OpenGL or Ceres (docs/design.md §1).
rotorwake_add_module(solver SOURCES src INCLUDE include HEADERS_PRIVATE src
  PUBLIC rotorwake::common Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
# sqrt without errno lets the Biot–Savart inner loop vectorise (docs/PERFORMANCE.md); the solver
# checks its results for finiteness itself and never reads errno.
target_compile_options(rotorwake_solver PRIVATE -fno-math-errno)
# MPI target distribution (distributed.cc; docs/PERFORMANCE.md "MPI"): MPI stays private to the
# solver, no public header includes mpi.h.
if(ROTORWAKE_WITH_MPI)
  target_compile_definitions(rotorwake_solver PRIVATE ROTORWAKE_WITH_MPI)
  target_link_libraries(rotorwake_solver PRIVATE MPI::MPI_CXX)
endif()
