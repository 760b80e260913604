# rotorwake::solver — the free-vortex wake physics. Depends on no other rotorwake module and on
# nothing that touches files, YAML, OpenGL or Ceres (DESIGN §1).
file(GLOB ROTORWAKE_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rotorwake_solver ${ROTORWAKE_SOLVER_SOURCES})
add_library(rotorwake::solver ALIAS rotorwake_solver)
target_include_directories(rotorwake_solver
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorwake_solver PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
# sqrt without errno lets the Biot–Savart inner loop vectorise (docs/PERFORMANCE.md); the solver
# checks its results for finiteness itself and never reads errno.
target_compile_options(rotorwake_solver PRIVATE -fno-math-errno)
# MPI target distribution (distributed.cc; docs/PERFORMANCE.md "MPI"): MPI stays private to the
# solver, no public header includes mpi.h.
if(ROTORWAKE_WITH_MPI)
  target_compile_definitions(rotorwake_solver PRIVATE ROTORWAKE_WITH_MPI)
  target_link_libraries(rotorwake_solver PRIVATE MPI::MPI_CXX)
endif()
