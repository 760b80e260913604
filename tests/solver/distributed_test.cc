// The single-process side of solver/distributed.h (the multi-rank side runs under mpirun in
// tests/cli/app/mpi_run_test.cc): target blocks tile [0, n) exactly, and in one process every
// evaluation stays local and DistributeTargets adds the evaluator's result in place. Exact
// (integer counts; copies and one addition of the same numbers).
#include "rotorwake/solver/distributed.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace rotorwake::solver {
namespace {

TEST(TargetBlockTest, BlocksTileTheRangeInRankOrderAndDifferByAtMostOne) {
  for (std::size_t n : {0u, 1u, 5u, 7u, 1000u, 1001u}) {
    for (int ranks : {1, 2, 3, 4, 8}) {
      std::size_t next = 0, smallest = n, largest = 0;
      for (int r = 0; r < ranks; ++r) {
        const TargetRange b = TargetBlock(n, r, ranks);
        EXPECT_EQ(b.begin, next) << "n " << n << " ranks " << ranks << " rank " << r;
        EXPECT_GE(b.end, b.begin);
        next = b.end;
        smallest = std::min(smallest, b.end - b.begin);
        largest = std::max(largest, b.end - b.begin);
      }
      EXPECT_EQ(next, n) << "n " << n << " ranks " << ranks;
      EXPECT_LE(largest - smallest, 1u) << "n " << n << " ranks " << ranks;
    }
  }
}

TEST(DistributedTest, OneProcessIsRankZeroOfOneAndNeverSplits) {
  EXPECT_EQ(Rank(), 0);
  EXPECT_EQ(Ranks(), 1);
  EXPECT_FALSE(Distributed());
  EXPECT_FALSE(ShouldDistribute(1'000'000, 1'000'000));
}

TEST(DistributedTest, OneProcessEvaluatesAllTargetsInPlace) {
  VelocityArrays out;
  out.resize(3);
  out.x = {1.0, 2.0, 3.0};
  int calls = 0;
  DistributeTargets(
      3,
      [&](std::size_t begin, std::size_t end, VelocityArrays* part) {
        ++calls;
        EXPECT_EQ(begin, 0u);
        EXPECT_EQ(end, 3u);
        for (std::size_t i = begin; i < end; ++i)
          part->x[i - begin] += 0.5 * static_cast<double>(i);
      },
      &out);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(out.x, (std::vector<double>{1.0, 2.5, 4.0}));
  EXPECT_EQ(Counters().distributed_evaluations, 0);
}

TEST(DistributedTest, SlicePointsCopiesTheRange) {
  PointArrays p;
  for (int i = 0; i < 5; ++i) p.push_back({1.0 * i, 10.0 * i, 100.0 * i});
  const PointArrays s = SlicePoints(p, 1, 4);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.at(0), p.at(1));
  EXPECT_EQ(s.at(2), p.at(3));
}

}  // namespace
}  // namespace rotorwake::solver
