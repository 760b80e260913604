// MPI target distribution (distributed.h). Without ROTORWAKE_WITH_MPI only the serial paths are
// compiled; with it, MPI is used only when a launcher started the process.
#include "rotorwake/solver/distributed.h"

#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#ifdef ROTORWAKE_WITH_MPI
#include <mpi.h>
#endif

namespace rotorwake::solver {
namespace {

// Process-wide state, set once by DistributedSession before any evaluation.
int g_rank = 0;
int g_ranks = 1;
[[maybe_unused]] bool g_mpi_started = false;  // used only WITH_MPI
double g_min_interactions = kDefaultMinDistributedInteractions;
DistributionCounters g_counters;
int g_local_scopes = 0;  // LocalEvaluationScope nesting depth

#ifdef ROTORWAKE_WITH_MPI
// Set by mpirun/mpiexec (Open MPI), Hydra (MPICH) and PMIx launchers (srun, prterun).
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}
#endif

}  // namespace

DistributedSession::DistributedSession(int* argc, char*** argv) {
  if (const char* text = std::getenv("ROTORWAKE_MPI_MIN_INTERACTIONS")) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(v) || v < 0.0) {
      error_ = std::string("environment variable ROTORWAKE_MPI_MIN_INTERACTIONS: '") + text +
               "' is not a number >= 0 (the least sources x targets split across MPI ranks)";
    } else {
      g_min_interactions = v;
    }
  }
#ifdef ROTORWAKE_WITH_MPI
  if (!LaunchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_mpi_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_ranks);
#else
  (void)argc;
  (void)argv;
#endif
}

DistributedSession::~DistributedSession() {
  if (!finished_) Finish(0);
}

int DistributedSession::Finish(int exit_code) {
  if (finished_) return exit_code;
  finished_ = true;
#ifdef ROTORWAKE_WITH_MPI
  if (!g_mpi_started) return exit_code;
  if (exit_code != 0 && g_ranks > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
  MPI_Finalize();
  g_mpi_started = false;
#endif
  return exit_code;
}

bool BuiltWithMpi() {
#ifdef ROTORWAKE_WITH_MPI
  return true;
#else
  return false;
#endif
}

int Rank() { return g_rank; }
int Ranks() { return g_ranks; }
bool Distributed() { return g_ranks > 1; }

void Barrier() {
#ifdef ROTORWAKE_WITH_MPI
  if (g_ranks > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}
double MinDistributedInteractions() { return g_min_interactions; }

LocalEvaluationScope::LocalEvaluationScope() { ++g_local_scopes; }
LocalEvaluationScope::~LocalEvaluationScope() { --g_local_scopes; }

bool ShouldDistribute(std::size_t n_sources, std::size_t n_targets) {
  if (g_ranks <= 1 || g_local_scopes > 0 || omp_in_parallel()) return false;
  // Allgatherv counts are ints: 3 doubles per target.
  if (n_targets < static_cast<std::size_t>(g_ranks) || n_targets > INT_MAX / 3) return false;
  return static_cast<double>(n_sources) * static_cast<double>(n_targets) >= g_min_interactions;
}

TargetRange TargetBlock(std::size_t n, int rank, int ranks) {
  const auto p = static_cast<std::size_t>(ranks);
  const auto r = static_cast<std::size_t>(rank);
  const std::size_t base = n / p, extra = n % p;
  TargetRange range;
  range.begin = r * base + std::min(r, extra);
  range.end = range.begin + base + (r < extra ? 1 : 0);
  return range;
}

PointArrays SlicePoints(const PointArrays& points, std::size_t begin, std::size_t end) {
  PointArrays slice;
  slice.x.assign(points.x.begin() + begin, points.x.begin() + end);
  slice.y.assign(points.y.begin() + begin, points.y.begin() + end);
  slice.z.assign(points.z.begin() + begin, points.z.begin() + end);
  return slice;
}

void DistributeTargets(std::size_t n_targets, const TargetEvaluator& evaluate,
                       VelocityArrays* out) {
  if (g_ranks <= 1) {
    evaluate(0, n_targets, out);
    return;
  }
#ifdef ROTORWAKE_WITH_MPI
  const TargetRange mine = TargetBlock(n_targets, g_rank, g_ranks);
  const std::size_t m = mine.end - mine.begin;
  VelocityArrays part;
  part.resize(m);
  evaluate(mine.begin, mine.end, &part);
  // One collective: each rank sends its block as [x… | y… | z…], so rank r's data start at
  // 3·begin_r in the receive buffer.
  std::vector<double> send(3 * m);
  for (std::size_t i = 0; i < m; ++i) {
    send[i] = part.x[i];
    send[m + i] = part.y[i];
    send[2 * m + i] = part.z[i];
  }
  std::vector<int> counts(g_ranks), displs(g_ranks);
  for (int r = 0; r < g_ranks; ++r) {
    const TargetRange b = TargetBlock(n_targets, r, g_ranks);
    counts[r] = static_cast<int>(3 * (b.end - b.begin));
    displs[r] = static_cast<int>(3 * b.begin);
  }
  std::vector<double> all(3 * n_targets);
  MPI_Allgatherv(send.data(), counts[g_rank], MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  // out += part, as the serial kernel adds its sum to out: same operands, same bits.
  for (int r = 0; r < g_ranks; ++r) {
    const TargetRange b = TargetBlock(n_targets, r, g_ranks);
    const std::size_t mr = b.end - b.begin;
    const double* block = all.data() + displs[r];
    for (std::size_t i = 0; i < mr; ++i) {
      out->x[b.begin + i] += block[i];
      out->y[b.begin + i] += block[mr + i];
      out->z[b.begin + i] += block[2 * mr + i];
    }
  }
  ++g_counters.distributed_evaluations;
  g_counters.targets_distributed += static_cast<std::int64_t>(n_targets);
#else
  evaluate(0, n_targets, out);  // unreachable: g_ranks is 1 without MPI
#endif
}

DistributionCounters Counters() { return g_counters; }

}  // namespace rotorwake::solver
