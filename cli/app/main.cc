// rotorwake command-line entry point: parses the command, runs it, maps results to exit codes.
// The DistributedSession owns MPI (MPI_Init/Finalize) in an MPI build started by mpirun; it is a
// no-op otherwise (solver/include/rotorwake/solver/distributed.h, docs/PERFORMANCE.md "MPI").
#include <cstdio>

#include "app.h"
#include "rotorwake/solver/distributed.h"

int main(int argc, char** argv) {
  rotorwake::solver::DistributedSession session(&argc, &argv);
  if (!session.error().empty()) {
    std::fprintf(stderr, "rotorwake: %s\n", session.error().c_str());
    return session.Finish(rotorwake::cli::kExitBadInput);
  }
  return session.Finish(rotorwake::cli::RunApp(argc, argv));
}
