#include "core/io/seed_rig_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/io/seed_rig_reader.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Three bones with names, rotated rest frames and limits that need all 17 digits.
rig::Skeleton NamedSkeleton() {
  const Mat3 tilt = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Mat3 quarter = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 0),
                                  testing::MakeBone(0, Vec3(0.1, 0.2, 0.3), 1.0 / 3.0, tilt),
                                  testing::MakeBone(1, Vec3(-1e-17, 1.5, 2), 0.75, quarter)};
  const char* names[3] = {"hip", "thigh \"left\"", "shin"};
  for (int i = 0; i < 3; ++i) bones[static_cast<size_t>(i)].name = names[i];
  bones[0].xzx_min = bones[0].xzx_max = Vec3::Zero();
  bones[1].weight_column = 1;
  bones[1].xzx_min = Vec3(-10.5, -0.1, 0);
  bones[1].xzx_max = Vec3(10.5, 2.0 / 3.0, 1e10);
  bones[2].weight_column = 0;
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), "test");
  EXPECT_TRUE(skeleton.ok()) << skeleton.error().message;
  return std::move(skeleton).value();
}

// A fan of 3 triangles around vertex 0 with normals of norm exactly 1 (the reader renormalises
// normals, which keeps these bits), and weights shared between bones 1 and 2.
rig::Rig HandBuiltRig() {
  rig::Rig rig;
  rig.skeleton = NamedSkeleton();
  rig.mesh.vertices.resize(5, 3);
  rig.mesh.vertices << 0, 0, 0, 1, 0.1, 0, 0.3, 1, 1.0 / 3.0, -1, 0.5, 0, 0, -1, 1e-12;
  rig.mesh.triangles.resize(3, 3);
  rig.mesh.triangles << 0, 1, 2, 0, 2, 3, 0, 3, 4;
  rig.mesh.normals.resize(5, 3);
  rig.mesh.normals << 0, 0, 1, 0.6, 0.8, 0, 0, -1, 0, -0.8, 0, 0.6, 1, 0, 0;
  Eigen::MatrixXd dense(5, 2);  // column 0: bone 2, column 1: bone 1
  dense << 0, 1, 0.3, 0.7, 1.0 / 3.0, 2.0 / 3.0, 1, 0, 0.1, 0.2;
  Result<rig::SkinWeights> weights = rig::SkinWeights::FromDense(dense, rig.skeleton, "test");
  EXPECT_TRUE(weights.ok()) << weights.error().message;
  rig.weights = std::move(weights).value();
  return rig;
}

void ExpectSameSkeleton(const rig::Skeleton& actual, const rig::Skeleton& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (int i = 0; i < expected.size(); ++i) {
    const rig::Bone& a = actual.bone(i);
    const rig::Bone& e = expected.bone(i);
    EXPECT_EQ(a.name, e.name) << "bone " << i;
    EXPECT_EQ(a.parent, e.parent) << "bone " << i;
    EXPECT_EQ(a.weight_column, e.weight_column) << "bone " << i;
    EXPECT_EQ(a.length, e.length) << "bone " << i;
    EXPECT_EQ(a.rest_T.matrix(), e.rest_T.matrix()) << "bone " << i;
    EXPECT_EQ(a.xzx_min, e.xzx_min) << "bone " << i;
    EXPECT_EQ(a.xzx_max, e.xzx_max) << "bone " << i;
  }
}

// The same dense weight matrix (bone order and slots may differ: FromSparse keeps its slots'
// order, the reader the bones'), entries within `tolerance`.
void ExpectSameWeights(const rig::SkinWeights& actual, const rig::SkinWeights& expected,
                       const rig::Skeleton& skeleton, double tolerance) {
  ASSERT_EQ(actual.vertex_count(), expected.vertex_count());
  const Eigen::MatrixXd a = actual.ToDense(skeleton), e = expected.ToDense(skeleton);
  ASSERT_EQ(a.rows(), e.rows());
  ASSERT_EQ(a.cols(), e.cols());
  if (a.size() > 0) {
    EXPECT_LE((a - e).cwiseAbs().maxCoeff(), tolerance);
  }
}

// The largest absolute difference between two normal arrays of equal shape.
double MaxDifference(const MatX3d& a, const MatX3d& b) {
  EXPECT_EQ(a.rows(), b.rows());
  return a.rows() == b.rows() && a.rows() > 0 ? (a - b).cwiseAbs().maxCoeff() : 0.0;
}

class SeedRigWriterTest : public ::testing::Test {
 protected:
  std::string dir_ = testing::MakeTempDir("seed-rig-writer");
};

TEST_F(SeedRigWriterTest, HandBuiltRigReadsBackEqual) {
  const rig::Rig rig = HandBuiltRig();
  const std::string json_path = dir_ + "/rig.json";
  const Status status = WriteSeedRig(rig, {2, 1}, json_path);
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_TRUE(fs::is_regular_file(dir_ + "/rig.ply"));
  EXPECT_TRUE(fs::is_regular_file(dir_ + "/rig.dmat"));

  const Result<RigFile> seed = ReadSeedRig(json_path);
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  ASSERT_EQ(seed->warnings.size(), 1u);  // row 4 sums to 0.3, written and read as it is
  EXPECT_EQ(seed->warnings[0].rfind("rig.dmat: row 4: weights sum to 0.3", 0), 0u)
      << seed->warnings[0];
  EXPECT_EQ(seed->rig.name, "rig");
  EXPECT_EQ(rig::HandleBones(seed->ik_handles), (std::vector<int>{2, 1}));
  ExpectSameSkeleton(seed->rig.skeleton, rig.skeleton);
  EXPECT_EQ(seed->rig.skeleton.bone(1).name, "thigh \"left\"");
  EXPECT_EQ(seed->rig.skeleton.bone(1).length, 1.0 / 3.0);
  EXPECT_EQ(seed->rig.skeleton.bone(1).xzx_max, Vec3(10.5, 2.0 / 3.0, 1e10));
  EXPECT_EQ(seed->rig.mesh.vertices, rig.mesh.vertices);
  EXPECT_EQ(seed->rig.mesh.normals, rig.mesh.normals);
  EXPECT_EQ(seed->rig.mesh.triangles, rig.mesh.triangles);
  ExpectSameWeights(seed->rig.weights, rig.weights, rig.skeleton, 1e-15);
  EXPECT_EQ(seed->rig.weights.HeaviestBone(2), 1);  // 2/3 on column 1 = bone 1
  EXPECT_EQ(seed->rig.weights.ToDense(seed->rig.skeleton).row(4).maxCoeff(), 0.2);  // as written
}

// Stiffness and preferred bends are written only where a bone has them, and read back exactly.
TEST_F(SeedRigWriterTest, IkTuningRoundTrips) {
  const rig::Skeleton named = NamedSkeleton();
  std::vector<rig::Bone> bones(named.bones().begin(), named.bones().end());
  bones[1].stiffness = Vec3(0.25, 1.0 / 3.0, 1);
  bones[2].preferred_xzx = Vec3(0, 90, -12.5);
  const rig::Skeleton skeleton = rig::Skeleton::Create(std::move(bones), "tuned").value();
  const std::string text = SeedRigJsonText(skeleton, "", "", {});
  const Json json = Json::parse(text);
  EXPECT_FALSE(json["bones"][0].contains("stiffness"));
  EXPECT_FALSE(json["bones"][0].contains("preferred_xzx"));
  const std::string path = dir_ + "/tuned.json";
  ASSERT_TRUE(WriteSeedRig(rig::Rig{"tuned", skeleton, {}, {}, {}, {}}, {}, path).ok());
  const Result<RigFile> seed = ReadSeedRig(path);
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_EQ(seed->rig.skeleton.bone(0).stiffness, Vec3::Zero());
  EXPECT_FALSE(seed->rig.skeleton.bone(0).preferred_xzx.has_value());
  EXPECT_EQ(seed->rig.skeleton.bone(1).stiffness, Vec3(0.25, 1.0 / 3.0, 1));
  EXPECT_EQ(seed->rig.skeleton.bone(2).preferred_xzx, Vec3(0, 90, -12.5));
}

TEST_F(SeedRigWriterTest, JsonHasTheReaderKeys) {
  const rig::Skeleton skeleton = NamedSkeleton();
  const Json json = Json::parse(SeedRigJsonText(skeleton, "a.ply", "a.dmat", {1}));
  EXPECT_EQ(json["model"], Json({{"file", "a.ply"}}));
  EXPECT_EQ(json["weights"], Json({{"file", "a.dmat"}}));
  EXPECT_EQ(json["ik_constraints"], Json::array({1}));
  ASSERT_EQ(json["bones"].size(), 3u);
  const Json& shin = json["bones"][2];
  EXPECT_EQ(shin["name"], "shin");
  EXPECT_EQ(shin["parent_id"], 1);
  EXPECT_EQ(shin["weight_id"], 0);
  EXPECT_EQ(shin["length"], 0.75);
  EXPECT_EQ(shin["rest_T"].size(), 4u);
  EXPECT_EQ(shin["rest_T"][1][3], 1.5);
  EXPECT_EQ(shin["rest_T"][0][3], -1e-17);
  EXPECT_EQ(shin["rest_T"][3], Json::array({0, 0, 0, 1}));
  EXPECT_EQ(shin["xzx_min"], Json::array({-180, -180, -180}));
  EXPECT_EQ(json["bones"][0]["weight_id"], -1);
}

TEST_F(SeedRigWriterTest, EmptyFileNamesAndHandlesOmitTheirKeys) {
  const Json json = Json::parse(SeedRigJsonText(NamedSkeleton(), "", "", {}));
  EXPECT_FALSE(json.contains("model"));
  EXPECT_FALSE(json.contains("weights"));
  EXPECT_FALSE(json.contains("ik_constraints"));
  EXPECT_EQ(json["bones"].size(), 3u);
}

TEST_F(SeedRigWriterTest, SkeletonOnlyRigWritesOnlyTheJson) {
  rig::Rig rig;
  rig.skeleton = NamedSkeleton();
  const std::string json_path = dir_ + "/bare.json";
  ASSERT_TRUE(WriteSeedRig(rig, {}, json_path).ok());
  EXPECT_FALSE(fs::exists(dir_ + "/bare.ply"));
  EXPECT_FALSE(fs::exists(dir_ + "/bare.dmat"));
  const Result<RigFile> seed = ReadSeedRig(json_path);
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  ExpectSameSkeleton(seed->rig.skeleton, rig.skeleton);
  EXPECT_FALSE(seed->rig.has_mesh());
  EXPECT_FALSE(seed->rig.has_weights());
  EXPECT_TRUE(seed->warnings.empty());
  EXPECT_TRUE(rig::HandleBones(seed->ik_handles).empty());
}

TEST_F(SeedRigWriterTest, ReorderedSkeletonKeepsSkeletonIndices) {
  // Input order child first: the skeleton puts the root first, the file is in skeleton order.
  std::vector<rig::Bone> bones = {testing::MakeBone(1, Vec3(1, 0, 0), 1),
                                  testing::MakeBone(-1, Vec3::Zero(), 1)};
  bones[0].name = "child";
  bones[1].name = "root";
  rig::Rig rig;
  rig.skeleton = std::move(rig::Skeleton::Create(std::move(bones), "test").value());
  ASSERT_EQ(rig.skeleton.bone(0).name, "root");
  const std::string json_path = dir_ + "/order.json";
  ASSERT_TRUE(WriteSeedRig(rig, {1}, json_path).ok());
  const Result<RigFile> seed = ReadSeedRig(json_path);
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  ExpectSameSkeleton(seed->rig.skeleton, rig.skeleton);
  EXPECT_EQ(seed->rig.skeleton.bone(1).parent, 0);
  EXPECT_EQ(rig::HandleBones(seed->ik_handles), std::vector<int>{1});
}

TEST_F(SeedRigWriterTest, ErrorNamesTheFirstFileAndWritesNoJson) {
  const std::string json_path = dir_ + "/missing/rig.json";
  const Status status = WriteSeedRig(HandBuiltRig(), {}, json_path);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("rig.ply"), std::string::npos) << status.error().message;
  EXPECT_FALSE(fs::exists(json_path));
}

// Read -> write -> read of a shared seed rig gives the same rig. Normals are compared within
// 1e-15: each read renormalises them, which may move the last bit.
void ExpectSharedRoundTrip(const std::string& name, const std::string& dir) {
  const Result<RigFile> first = ReadSeedRig(testing::SharedDataPath("seed-rigs/" + name));
  ASSERT_TRUE(first.ok()) << first.error().message;
  const std::string json_path = dir + "/" + name;
  const Status status = WriteSeedRig(first->rig, rig::HandleBones(first->ik_handles), json_path);
  ASSERT_TRUE(status.ok()) << status.error().message;
  const Result<RigFile> second = ReadSeedRig(json_path);
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_EQ(second->rig.name, first->rig.name);
  ExpectSameSkeleton(second->rig.skeleton, first->rig.skeleton);
  EXPECT_EQ(second->rig.mesh.vertices, first->rig.mesh.vertices);
  EXPECT_EQ(second->rig.mesh.triangles, first->rig.mesh.triangles);
  EXPECT_LE(MaxDifference(second->rig.mesh.normals, first->rig.mesh.normals), 1e-15);
  EXPECT_EQ(second->rig.has_weights(), first->rig.has_weights());
  ExpectSameWeights(second->rig.weights, first->rig.weights, first->rig.skeleton, 1e-15);
  EXPECT_EQ(rig::HandleBones(second->ik_handles), rig::HandleBones(first->ik_handles));
}

TEST_F(SeedRigWriterTest, RobotArmRoundTrip) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  ExpectSharedRoundTrip("robot-arm.json", dir_);
}

TEST_F(SeedRigWriterTest, IkeaLampRoundTripKeepsItsHandle) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  ExpectSharedRoundTrip("ikea-lamp.json", dir_);
  // The lamp's file names one IK handle, "ik_constraints": 4 (bone 4 of the file, which keeps
  // its index in the skeleton); the written file names the same one.
  const Result<RigFile> shared = ReadSeedRig(testing::SharedDataPath("seed-rigs/ikea-lamp.json"));
  ASSERT_TRUE(shared.ok()) << shared.error().message;
  EXPECT_EQ(rig::HandleBones(shared->ik_handles), std::vector<int>{4});
  const Result<RigFile> written = ReadSeedRig(dir_ + "/ikea-lamp.json");
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(rig::HandleBones(written->ik_handles), std::vector<int>{4});
}

TEST_F(SeedRigWriterTest, BeastWithoutWeightsRoundTrip) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/beast.json");
  ExpectSharedRoundTrip("beast.json", dir_);
  EXPECT_FALSE(fs::exists(dir_ + "/beast.dmat"));
}

}  // namespace
}  // namespace marionette::io
