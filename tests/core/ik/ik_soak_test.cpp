// The IK soak in CI (docs/RELIABILITY.md, "IK soak"): the first 10^5 random problems of
// tests/support/random_ik_problem.h, in four shards of 25,000 so that ctest -j2 spreads them.
// The ik_soak program runs the full 10^6. A failure names the problem; `ik_soak --first K
// --count 1` solves problem K alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

#include "tests/support/ik_soak_run.h"
#include "tests/support/ik_soak_settings.h"
#include "tests/support/random_ik_problem.h"

namespace marionette::testing {
namespace {

constexpr std::uint64_t kShard = 25000;

std::string Failures(const IkSoakTally& t) {
  std::string text;
  for (const std::string& line : t.failures) text += "\n  " + line;
  return text;
}

// No check failed (ik_soak_check.h), and no solve's CPU time ran past its budget by more than
// the slack (ik_soak_tally.h). Wall time is printed, not judged: on a shared machine it also
// counts the time other processes had the core.
void ExpectPasses(const IkSoakTally& t) {
  EXPECT_EQ(t.non_finite, 0) << Failures(t);
  EXPECT_EQ(t.limit_violations, 0) << Failures(t);
  EXPECT_EQ(t.energy_increases, 0) << Failures(t);
  EXPECT_EQ(t.energy_misreports, 0) << Failures(t);
  EXPECT_EQ(t.over_budget_cpu_every_time, 0) << Failures(t);
}

void RunShard(std::uint64_t shard) {
  const auto start = std::chrono::steady_clock::now();
  const IkSoakTallies t = RunIkSoak(shard * kShard, kShard, 1);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string name = "shard " + std::to_string(shard);
  t.fast.Print(stdout, name + ", fast solver:", seconds);
  t.seed.Print(stdout, name + ", seed solver (the subset; seconds: its solves' sum):",
               t.seed.SolveSeconds());
  EXPECT_EQ(t.fast.problems, static_cast<long>(kShard));
  EXPECT_GT(t.seed.problems, 100);
  // Every way a solve ends occurs in at least 5 % of the shard (measured: 16 % converged, 27 %
  // stalled, 21 % limit, 36 % budget).
  for (size_t reason = 0; reason < t.fast.stop_reasons.size(); ++reason) {
    EXPECT_GE(t.fast.stop_reasons[reason], static_cast<long>(kShard / 20))
        << ik::StopReasonName(static_cast<ik::StopReason>(reason));
  }
  ExpectPasses(t.fast);
  ExpectPasses(t.seed);
}

TEST(IkSoak, Problems0To24999) { RunShard(0); }
TEST(IkSoak, Problems25000To49999) { RunShard(1); }
TEST(IkSoak, Problems50000To74999) { RunShard(2); }
TEST(IkSoak, Problems75000To99999) { RunShard(3); }

TEST(IkSoak, ProblemsAreTheSameForTheSameIndex) {
  const RandomIkProblem a = MakeRandomIkProblem(4321, kIkSoakBudgetMicroseconds);
  const RandomIkProblem b = MakeRandomIkProblem(4321, kIkSoakBudgetMicroseconds);
  ASSERT_EQ(a.skeleton.size(), b.skeleton.size());
  for (int i = 0; i < a.skeleton.size(); ++i) {
    EXPECT_EQ(a.skeleton.bone(i).rest_T.matrix(), b.skeleton.bone(i).rest_T.matrix());
    EXPECT_EQ(a.skeleton.bone(i).xzx_min, b.skeleton.bone(i).xzx_min);
    EXPECT_EQ(a.start[static_cast<size_t>(i)], b.start[static_cast<size_t>(i)]);
  }
  ASSERT_EQ(a.problem.handles.size(), b.problem.handles.size());
  for (size_t h = 0; h < a.problem.handles.size(); ++h) {
    EXPECT_EQ(a.problem.handles[h].target, b.problem.handles[h].target);
  }
  EXPECT_NE(MakeRandomIkProblem(4322, 1).skeleton.bone(0).rest_T.matrix(),
            a.skeleton.bone(0).rest_T.matrix());
}

// What the first 10^4 problems hold: every bone count from 1 to 200 is possible and both ends
// occur; zero-length bones, equal limits, rigs locked entirely, every target kind, denormal
// target coordinates; every start angle within its limits.
TEST(IkSoak, ProblemsCoverTheSoakCases) {
  int fewest = 1000, most = 0, zero_length = 0, equal_limits = 0, all_locked = 0, denormal = 0;
  int kinds[5] = {};
  for (std::uint64_t index = 0; index < 10000; ++index) {
    const RandomIkProblem p = MakeRandomIkProblem(index, kIkSoakBudgetMicroseconds);
    const rig::Skeleton& s = p.skeleton;
    fewest = std::min(fewest, s.size());
    most = std::max(most, s.size());
    bool locked = true;
    for (int i = 0; i < s.size(); ++i) {
      const rig::Bone& b = s.bone(i);
      zero_length += b.length == 0;
      equal_limits += (b.xzx_min.array() == b.xzx_max.array()).count();
      locked = locked && b.xzx_min == b.xzx_max;
      for (int c = 0; c < 3; ++c) {
        const double v = p.start[static_cast<size_t>(i)][c];
        ASSERT_TRUE(v >= b.xzx_min[c] && v <= b.xzx_max[c]) << DescribeRandomIkProblem(p);
      }
    }
    all_locked += locked;
    for (size_t h = 0; h < p.problem.handles.size(); ++h) {
      ++kinds[static_cast<int>(p.target_kinds[h])];
      const Vec3& q = p.problem.handles[h].target;
      for (int k = 0; k < 3; ++k) {
        denormal += std::fpclassify(q[k]) == FP_SUBNORMAL;
      }
    }
  }
  EXPECT_EQ(fewest, 1);
  EXPECT_EQ(most, 200);
  EXPECT_GT(zero_length, 1000);
  EXPECT_GT(equal_limits, 10000);
  EXPECT_GT(all_locked, 100);
  EXPECT_GT(denormal, 10);
  for (int kind = 0; kind < 5; ++kind) {
    EXPECT_GT(kinds[kind], 1000) << TargetKindName(static_cast<TargetKind>(kind));
  }
}

}  // namespace
}  // namespace marionette::testing
