#include "core/ik/seed_solver.h"

#include <gtest/gtest.h>

#include "core/io/seed_rig_reader.h"
#include "tests/support/test_data.h"

namespace marionette::ik {
namespace {

TEST(SeedSolver, IkeaLampEnergyHistoryMatchesTheLecture) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const io::SeedRig seed =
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

}  // namespace
}  // namespace marionette::ik
