#include "core/rig/ik_chain.h"

#include <gtest/gtest.h>

#include "tests/support/rig_builders.h"

namespace marionette::rig {
namespace {

TEST(IkChain, ABoneAndAtMostNAncestorsNearestFirst) {
  const Skeleton chain = testing::MakeChain(5, 1.0);  // 0 <- 1 <- 2 <- 3 <- 4
  EXPECT_EQ(ChainBones(chain, 4, 1), (std::vector<int>{4, 3}));
  EXPECT_EQ(ChainBones(chain, 4, 3), (std::vector<int>{4, 3, 2, 1}));
  EXPECT_EQ(ChainBones(chain, 2, 7), (std::vector<int>{2, 1, 0}));        // stops at the root
  EXPECT_EQ(ChainBones(chain, 4, 0), (std::vector<int>{4, 3, 2, 1, 0}));  // 0: to the root
  EXPECT_EQ(ChainBones(chain, 0, 0), (std::vector<int>{0}));
}

}  // namespace
}  // namespace marionette::rig
