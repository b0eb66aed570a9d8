// `marionette ik` run as a real process; results checked against core FK in the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/ui/default_character_path.h"
#include "core/character/humanoid_skeleton.h"
#include "core/io/seed_rig_reader.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

using nlohmann::json;

std::string Lamp() { return "'" + testing::SharedDataPath("seed-rigs/ikea-lamp.json") + "'"; }

std::vector<Vec3> PoseOf(const json& doc) {
  std::vector<Vec3> pose;
  for (const json& t : doc["pose"]) pose.emplace_back(t[0], t[1], t[2]);
  return pose;
}

Vec3 TipOf(const rig::Skeleton& s, const std::vector<Vec3>& pose, int bone) {
  AffineList t;
  kinematics::ForwardKinematics(s, kinematics::PoseFromEulerAngles(pose), &t);
  return kinematics::TransformedTips(s, t)[static_cast<size_t>(bone)];
}

TEST(IkVerb, SeedSolverReproducesTheLectureEnergyAfterTenIterations) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const testing::CommandResult run = testing::RunMarionette(
      "ik " + Lamp() + " --target 4=0.19,0.64,0.26949 --solver seed --max-iters 10 -o -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc["format"], "marionette-ik");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["solver"], "seed");
  EXPECT_EQ(doc["iterations"], 10);
  EXPECT_EQ(doc["stop_reason"], "budget");
  EXPECT_NEAR(doc["energy"].get<double>(), 9.07e-5, 0.01 * 9.07e-5);
}

TEST(IkVerb, FastSolverReachesTheTargetAndTheReportedTipsMatchFk) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const std::string dir = testing::MakeTempDir("ik");
  const testing::CommandResult run = testing::RunMarionette(
      "ik " + Lamp() + " --target bone_4=0.19,0.64,0.26949 -o '" + dir + "/ik.json'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in(dir + "/ik.json");
  const json doc = json::parse(in);
  EXPECT_EQ(doc["solver"], "fast");
  EXPECT_EQ(doc["stop_reason"], "converged");
  const io::RigFile seed =
      io::ReadSeedRig(testing::SharedDataPath("seed-rigs/ikea-lamp.json")).value();
  const std::vector<Vec3> pose = PoseOf(doc);
  const Vec3 tip = TipOf(seed.rig.skeleton, pose, 4);
  EXPECT_LE((tip - Vec3(0.19, 0.64, 0.26949)).norm(), 1e-6 * seed.rig.skeleton.RestSize());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(doc["tips"][4][k].get<double>(), tip[k], 1e-12);
  for (int i = 0; i < seed.rig.skeleton.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(pose[static_cast<size_t>(i)][c], seed.rig.skeleton.bone(i).xzx_min[c]);
      EXPECT_LE(pose[static_cast<size_t>(i)][c], seed.rig.skeleton.bone(i).xzx_max[c]);
    }
  }
  // The output is a pose file: eval --pose reads it and puts the tip at the same place.
  const testing::CommandResult eval =
      testing::RunMarionette("eval " + Lamp() + " --pose '" + dir + "/ik.json' --no-vertices -o -");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const json evaluated = json::parse(eval.out);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(evaluated["samples"][0]["tips"][4][k].get<double>(), tip[k], 1e-12);
  }
}

TEST(IkVerb, BadTargetsAndBonesAreRejectedWithExitTwo) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--target hand=0,0,0 -o -", "ikea-lamp.json: --target hand: no such bone"},
      {"--target 9=0,0,0 -o -", "--target 9: no such bone"},
      {"--target 4=nan,0,0 -o -", "ikea-lamp.json: handle 0 (bone_4): target is NaN"},
      {"--target 4=1,2 -o -", "--target 4=1,2: expected BONE=x,y,z"},
      {"--target 4=0,0,0 --solver magic -o -", "--solver magic: expected seed or fast"},
      {"--target 4=0,0,0 --pin 12 -o -", "--pin 12: no such bone"},
      {"--target 4=0,0,0 --pin-position 12 -o -", "--pin-position 12: no such bone"},
      {"--target 4=0,0,0 --chain 4=-1 -o -", "--chain 4=-1: expected BONE=N"},
      {"--target 4=0,0,0 --chain 4=two -o -", "--chain 4=two: expected BONE=N"},
      {"--target 4=0,0,0 --chain hand=2 -o -", "--chain hand: no such bone"},
      {"-o -", "missing --target"},
  };
  for (const Case& c : cases) {
    const testing::CommandResult run = testing::RunMarionette("ik " + Lamp() + " " + c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << ": " << run.err;
  }
  EXPECT_EQ(testing::RunMarionette("ik --help").exit_code, 0);
}

// The default character's keyframe file gives hand.L a chain up to the clavicle; --chain
// overrides it. Bones outside the chain keep their start angles exactly.
TEST(IkVerb, ChainsComeFromTheFileAndTheCommandLine) {
  const rig::Skeleton s = character::HumanoidSkeleton();
  std::vector<Vec3> arm(static_cast<size_t>(s.size()), Vec3::Zero());
  arm[static_cast<size_t>(s.FindBone("upper_arm.L"))] = Vec3(20, 40, 10);
  arm[static_cast<size_t>(s.FindBone("forearm.L"))] = Vec3(0, 60, 0);
  const Vec3 target = TipOf(s, arm, s.FindBone("hand.L"));
  const std::string args = "ik '" + app::DefaultCharacterPath() +
                           "' --target hand.L=" + std::to_string(target.x()) + "," +
                           std::to_string(target.y()) + "," + std::to_string(target.z()) +
                           " --pin foot.L --pin foot.R -o -";
  for (const auto& [extra, moving] :
       {std::pair{std::string(),
                  std::vector<std::string>{"hand.L", "forearm.L", "upper_arm.L", "clavicle.L"}},
        std::pair{std::string(" --chain hand.L=1"),
                  std::vector<std::string>{"hand.L", "forearm.L"}}}) {
    const testing::CommandResult run = testing::RunMarionette(args + extra);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::vector<Vec3> pose = PoseOf(json::parse(run.out));
    for (int b = 0; b < s.size(); ++b) {
      const bool in_chain = std::find(moving.begin(), moving.end(), s.bone(b).name) != moving.end();
      if (!in_chain) {
        EXPECT_EQ(pose[static_cast<size_t>(b)], Vec3::Zero()) << s.bone(b).name << extra;
      }
    }
    if (extra.empty()) {
      EXPECT_LE((TipOf(s, pose, s.FindBone("hand.L")) - target).norm(), 1e-5) << run.out;
    }
  }
}

TEST(IkVerb, InfiniteTargetStaysFinite) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const testing::CommandResult run =
      testing::RunMarionette("ik " + Lamp() + " --target 4=inf,0,-inf -o -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);  // would throw on NaN/inf text
  EXPECT_TRUE(std::isfinite(doc["energy"].get<double>()));
}

}  // namespace
}  // namespace marionette
