// OnionSkin: the poses at the neighbouring keys, cached per revision and key times.
#include "core/view/onion_skin.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/rig_builders.h"

namespace marionette::view {
namespace {

// The float FK's contract (forward_kinematics_f.h) on these 2-unit chains: 1e-6 × (1 + 2).
constexpr double kFloatFk = 3e-6;

std::unique_ptr<edit::Document> ChainWithThreeKeys() {
  rig::Rig rig;
  rig.skeleton = testing::MakeChain(1, 1.0);
  edit::DocumentState state;
  state.range = {.fps = 24.0, .start_frame = 0, .end_frame = 48};
  state.clip.tracks.push_back({.bone = 0,
                               .keys = {{.time = 0, .xzx = Vec3::Zero()},
                                        {.time = 1, .xzx = Vec3(0, 90, 0)},
                                        {.time = 2, .xzx = Vec3(0, 180, 0)}}});
  return std::make_unique<edit::Document>(std::move(rig), std::move(state), "one.json");
}

TEST(OnionSkin, NeighbourKeyTimesAreTheKeysEitherSide) {
  const std::unique_ptr<edit::Document> document = ChainWithThreeKeys();
  EXPECT_EQ(NeighbourKeyTimes(document->state().clip, 0.5), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(NeighbourKeyTimes(document->state().clip, 1.0), (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(NeighbourKeyTimes(document->state().clip, 2.5), (std::vector<double>{2.0}));
}

TEST(OnionSkin, GhostsArePosesAtThoseKeysAndStayCachedBetweenThem) {
  const std::unique_ptr<edit::Document> document = ChainWithThreeKeys();
  OnionSkin onion;
  const std::vector<GhostPose>* ghosts = &onion.Ghosts(*document, 1.5);
  ASSERT_EQ(ghosts->size(), 2u);
  EXPECT_EQ((*ghosts)[0].time, 1.0);
  // At the 90° key the bone's tip (1, 0, 0) is at (0, 1, 0); at 180°, at (−1, 0, 0).
  EXPECT_NEAR(((*ghosts)[0].transforms[0] * Vec3(1, 0, 0) - Vec3(0, 1, 0)).norm(), 0, kFloatFk);
  EXPECT_NEAR(((*ghosts)[1].transforms[0] * Vec3(1, 0, 0) - Vec3(-1, 0, 0)).norm(), 0, kFloatFk);
  EXPECT_EQ(&onion.Ghosts(*document, 1.7), ghosts);  // same neighbours, nothing recomputed
  EXPECT_EQ(onion.Ghosts(*document, 0.5)[0].time, 0.0);
}

}  // namespace
}  // namespace marionette::view
