#include "core/ik/seed_solver.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/io/seed_rig_reader.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::ik {
namespace {

TEST(SeedSolver, IkeaLampEnergyHistoryMatchesTheLecture) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const io::RigFile seed =
      io::ReadSeedRig(testing::SharedDataPath("seed-rigs/ikea-lamp.json")).value();
  const rig::Skeleton& s = seed.rig.skeleton;
  IkProblem problem;
  problem.handles.push_back({4, Vec3(0.19, 0.64, 0.26949), 1.0});
  const std::vector<Vec3> rest(static_cast<size_t>(s.size()), Vec3::Zero());
  const std::vector<std::pair<int, double>> expected = {
      {1, 2.78e-2}, {2, 8.78e-3}, {5, 1.53e-3}, {10, 9.07e-5}, {20, 1.95e-6}, {50, 2.37e-11}};
  for (const auto& [iterations, energy] : expected) {
    SeedSolverOptions options;
    options.max_iterations = iterations;
    const IkResult result = SolveSeed(s, problem, rest, options);
    EXPECT_EQ(result.iterations, iterations);
    EXPECT_NEAR(result.energy, energy, 0.01 * energy) << "after " << iterations << " iterations";
  }
}

TEST(SeedSolver, IsDeterministicAndRespectsLimits) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const io::RigFile seed =
      io::ReadSeedRig(testing::SharedDataPath("seed-rigs/ikea-lamp.json")).value();
  const rig::Skeleton& s = seed.rig.skeleton;
  IkProblem problem;
  problem.handles.push_back({4, Vec3(-0.5, 0.2, 0.9), 1.0});  // far outside the lamp's reach
  const std::vector<Vec3> rest(static_cast<size_t>(s.size()), Vec3::Zero());
  const IkResult a = SolveSeed(s, problem, rest);
  const IkResult b = SolveSeed(s, problem, rest);
  ASSERT_EQ(a.xzx.size(), b.xzx.size());
  EXPECT_EQ(std::memcmp(a.xzx.data(), b.xzx.data(), a.xzx.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(a.energy, b.energy);
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(a.xzx[static_cast<size_t>(i)][c], s.bone(i).xzx_min[c]);
      EXPECT_LE(a.xzx[static_cast<size_t>(i)][c], s.bone(i).xzx_max[c]);
    }
  }
}

TEST(SeedSolver, StopsWhenNoDecreaseIsPossible) {
  // A straight single bone asked to swing out of its bend plane: every gradient entry is 0, so
  // the lecture's method cannot move; our guard stops it at once instead of looping.
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0)};
  const rig::Skeleton s = std::move(rig::Skeleton::Create(bones, "bone").value());
  IkProblem problem;
  problem.handles.push_back({0, Vec3(0.6, 0, 0.8), 1.0});
  const IkResult r = SolveSeed(s, problem, {Vec3::Zero()});
  EXPECT_EQ(r.stop_reason, StopReason::kStalled);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.xzx[0], Vec3::Zero());
}

}  // namespace
}  // namespace marionette::ik
