// `marionette eval` run as a real process on the shared robot arm; values recomputed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>

#include "app/ui/default_character_path.h"
#include "core/edit/open_rig_file.h"
#include "core/io/seed_rig_reader.h"
#include "core/io/seed_rig_writer.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "core/skinning/dual_quaternion_skinning.h"
#include "tests/support/dense_rig.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

using nlohmann::json;

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// Robot-arm angles at t = 1 s, worked out from the file's keys by hand: bones 2, 3, 5 and 6 sit
// on keys; bone 4 (keys 0 @0, −30 @2, −20 @3) has m0 = −15, m1 = −20/3 on [0, 2] with s = ½:
// θ2 = ½·(−30) + ⅛·2·(−15) − ⅛·2·(−20/3) = −205/12.
std::vector<Vec3> RobotArmAtOneSecond() {
  return {Vec3::Zero(),    Vec3::Zero(), Vec3(-90, 0, 0), Vec3(0, 60, 0), Vec3(0, -205.0 / 12.0, 0),
          Vec3(0, -20, 0), Vec3(0, 0, 0)};
}

void ExpectTransformsEqual(const json& sample, const AffineList& expected) {
  ASSERT_EQ(sample["bone_transforms"].size(), expected.size());
  for (size_t b = 0; b < expected.size(); ++b) {
    const json& row_major = sample["bone_transforms"][b];
    ASSERT_EQ(row_major.size(), 12u);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(row_major[static_cast<size_t>(r * 4 + c)].get<double>(),
                    expected[b].matrix()(r, c), 1e-12)
            << "bone " << b << " (" << r << ", " << c << ")";
      }
    }
  }
}

TEST(EvalVerb, RobotArmAtOneSecondMatchesHandAngles) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string rig_path = testing::SharedDataPath("seed-rigs/robot-arm.json");
  const std::string out = testing::MakeTempDir("eval") + "/out.json";
  const testing::CommandResult run =
      testing::RunMarionette("eval '" + rig_path + "' --time 1 --time 0 -o '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = ReadJson(out);
  EXPECT_EQ(doc["format"], "marionette-eval");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["input"], "robot-arm.json");
  ASSERT_EQ(doc["bones"].size(), 7u);
  EXPECT_EQ(doc["bones"][3]["parent"], 2);
  ASSERT_EQ(doc["samples"].size(), 2u);
  EXPECT_EQ(doc["samples"][0]["time"], 1.0);

  const io::RigFile seed = io::ReadSeedRig(rig_path).value();
  const rig::Skeleton& s = seed.rig.skeleton;
  AffineList t;
  kinematics::ForwardKinematics(s, kinematics::PoseFromEulerAngles(RobotArmAtOneSecond()), &t);
  ExpectTransformsEqual(doc["samples"][0], t);
  const std::vector<Vec3> tips = kinematics::TransformedTips(s, t);
  for (size_t b = 0; b < tips.size(); ++b) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(doc["samples"][0]["tips"][b][static_cast<size_t>(k)].get<double>(), tips[b][k],
                  1e-12);
    }
  }
  // Rigid weights: each vertex follows the one bone it is bound to, v' = T_b v.
  const json& positions = doc["samples"][0]["positions"][0];
  ASSERT_EQ(positions.size(), 3u * 4646u);
  for (int v = 0; v < seed.rig.mesh.vertex_count(); v += 97) {
    const Vec3 expected =
        t[static_cast<size_t>(seed.rig.weights.bones(v)[0])] * Vec3(seed.rig.mesh.vertices.row(v));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(positions[static_cast<size_t>(3 * v + k)].get<double>(), expected[k], 1e-12);
    }
  }
  // t = 0 is the rest pose: identity transforms and the rest tips.
  AffineList rest;
  kinematics::ForwardKinematics(s, kinematics::RestPose(s.size()), &rest);
  ExpectTransformsEqual(doc["samples"][1], rest);
  EXPECT_NEAR(doc["samples"][1]["tips"][6][1].get<double>(), 0.7356997, 1e-12);  // Σ lengths
}

TEST(EvalVerb, PoseFileStrideAndNoVertices) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string dir = testing::MakeTempDir("eval");
  std::ofstream(dir + "/pose.json")
      << "[[0,0,0],[0,0,0],[-90,0,0],[0,60,0],[0,-17.083333333333332,0],"
         "[0,-20,0],[0,0,0]]";
  const std::string rig_path = testing::SharedDataPath("seed-rigs/robot-arm.json");
  testing::CommandResult run = testing::RunMarionette("eval '" + rig_path + "' --pose '" + dir +
                                                      "/pose.json' --stride 10 -o -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json posed = json::parse(run.out);
  EXPECT_EQ(posed["samples"][0]["positions"][0].size(), 3u * 465u);  // ceil(4646 / 10)
  run = testing::RunMarionette("eval '" + rig_path + "' --time 1 --no-vertices -o -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json timed = json::parse(run.out);
  EXPECT_FALSE(timed["samples"][0].contains("positions"));
  for (int b = 0; b < 7; ++b) {
    for (int e = 0; e < 12; ++e) {
      EXPECT_NEAR(posed["samples"][0]["bone_transforms"][b][e].get<double>(),
                  timed["samples"][0]["bone_transforms"][b][e].get<double>(), 1e-12);
    }
  }
}

// The lecture's formula written out: v'_j = Σ_i w_ij T_i v_j over every bone with a weight
// column (w_ij: the dense weight matrix's entry in bone i's column), posed space.
MatX3d PlainLinearBlend(const rig::Rig& rig, const AffineList& transforms) {
  const Eigen::MatrixXd w = rig.weights.ToDense(rig.skeleton);
  MatX3d out = MatX3d::Zero(rig.mesh.vertex_count(), 3);
  for (Eigen::Index v = 0; v < out.rows(); ++v) {
    const Vec3 rest = rig.mesh.vertices.row(v).transpose();
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < rig.skeleton.size(); ++i) {
      const int c = rig.skeleton.bone(i).weight_column;
      if (c >= 0) sum += w(v, c) * (transforms[static_cast<size_t>(i)] * rest);
    }
    out.row(v) = sum.transpose();
  }
  return out;
}

// A generated rig with 20 influences per vertex, some slightly negative (bounded biharmonic
// weights), written as a seed rig and evaluated by the real process in a random pose: every
// weight counts, none is pruned or renormalised. --skinning dqs gives the CPU DQS.
TEST(EvalVerb, DenseNegativeWeightsFollowTheLecturesFormulaExactly) {
  const rig::Rig rig = testing::MakeDenseRig(20, 21, 12, 5);
  const std::string dir = testing::MakeTempDir("eval-dense");
  ASSERT_TRUE(io::WriteSeedRig(rig, {}, dir + "/dense.json").ok());
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-70, 70);
  std::vector<Vec3> xzx(20);
  json pose = json::array();
  for (Vec3& a : xzx) {
    a = Vec3(angle(rng), angle(rng), angle(rng));
    pose.push_back({a.x(), a.y(), a.z()});
  }
  std::ofstream(dir + "/pose.json") << pose.dump();
  const AffineList transforms = kinematics::PosedTransforms(rig.skeleton, xzx);
  const MatX3d plain = PlainLinearBlend(rig, transforms);
  MatX3d dqs, unused;
  skinning::DualQuaternionSkinning(rig.mesh.vertices, MatX3d(), rig.weights, transforms, &dqs,
                                   &unused);
  for (const char* method : {"lbs", "dqs"}) {
    const testing::CommandResult run =
        testing::RunMarionette("eval '" + dir + "/dense.json' --pose '" + dir +
                               "/pose.json' --skinning " + method + " -o -");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");  // rows sum to 1: no warning
    const json positions = json::parse(run.out)["samples"][0]["positions"][0];
    const MatX3d& expected = std::string(method) == "lbs" ? plain : dqs;
    ASSERT_EQ(positions.size(), 3u * static_cast<size_t>(expected.rows()));
    double worst = 0;
    for (Eigen::Index v = 0; v < expected.rows(); ++v) {
      for (int c = 0; c < 3; ++c) {
        const double got = positions[static_cast<size_t>(3 * v + c)].get<double>();
        worst = std::max(worst,
                         std::abs(got - expected(v, c)) / std::max(1.0, std::abs(expected(v, c))));
      }
    }
    std::printf("dense rig, %s: worst relative difference %.3g\n", method, worst);
    EXPECT_LE(worst, 1e-12) << method;
  }
}

// The same on the default character and the shared seed rigs (the beast gets its automatic
// weights, as the process does): a random in-limit pose, the plain sum written above.
TEST(EvalVerb, EveryRigFollowsThePlainWeightedSum) {
  std::vector<std::string> inputs = {app::DefaultCharacterPath()};
  for (const char* name : {"robot-arm", "ikea-lamp", "beast"}) {
    const std::string file = std::string("seed-rigs/") + name + ".json";
    if (testing::HasSharedData(file)) inputs.push_back(testing::SharedDataPath(file));
  }
  std::mt19937 rng(29);
  for (const std::string& input : inputs) {
    Result<io::RigFile> loaded =
        edit::OpenRigFile(input, {.automatic_weights = true, .choice = {}});
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const rig::Rig& rig = loaded->rig;
    std::vector<Vec3> xzx(static_cast<size_t>(rig.skeleton.size()));
    json pose = json::array();
    for (int b = 0; b < rig.skeleton.size(); ++b) {
      for (int c = 0; c < 3; ++c) {
        const double lo = std::max(rig.skeleton.bone(b).xzx_min[c], -90.0);
        const double hi = std::min(rig.skeleton.bone(b).xzx_max[c], 90.0);
        xzx[static_cast<size_t>(b)][c] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      const Vec3& a = xzx[static_cast<size_t>(b)];
      pose.push_back({a.x(), a.y(), a.z()});
    }
    const std::string dir = testing::MakeTempDir("eval-plain");
    std::ofstream(dir + "/pose.json") << pose.dump();
    const testing::CommandResult run =
        testing::RunMarionette("eval '" + input + "' --pose '" + dir + "/pose.json' -o -");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json positions = json::parse(run.out)["samples"][0]["positions"][0];
    const MatX3d plain = PlainLinearBlend(rig, kinematics::PosedTransforms(rig.skeleton, xzx));
    ASSERT_EQ(positions.size(), 3u * static_cast<size_t>(plain.rows()));
    double worst = 0;
    for (Eigen::Index v = 0; v < plain.rows(); ++v) {
      for (int c = 0; c < 3; ++c) {
        const double got = positions[static_cast<size_t>(3 * v + c)].get<double>();
        worst = std::max(worst, std::abs(got - plain(v, c)) / std::max(1.0, std::abs(plain(v, c))));
      }
    }
    std::printf("%s: worst relative difference from the plain sum %.3g\n", rig.name.c_str(), worst);
    EXPECT_LE(worst, 1e-12) << input;
  }
}

// --range 0:2:0.5 samples 0, 0.5, 1, 1.5 and 2 s, in order with --time: each sample is the one
// --time gives for the same time, to the bit; a bad range is bad input with the reason.
TEST(EvalVerb, RangeSamplesLikeTheTimesItStandsFor) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string rig = testing::SharedDataPath("seed-rigs/robot-arm.json");
  const std::string dir = testing::MakeTempDir("eval-range");
  ASSERT_EQ(testing::RunMarionette("eval '" + rig + "' --time 3 --range 0:2:0.5 -o '" + dir +
                                   "/range.json'")
                .exit_code,
            0);
  ASSERT_EQ(testing::RunMarionette("eval '" + rig +
                                   "' --time 3 --time 0 --time 0.5 --time 1 --time 1.5 --time 2 "
                                   "-o '" +
                                   dir + "/times.json'")
                .exit_code,
            0);
  const json range = ReadJson(dir + "/range.json"), times = ReadJson(dir + "/times.json");
  ASSERT_EQ(range["samples"].size(), 6u);
  const std::vector<double> expected = {3, 0, 0.5, 1, 1.5, 2};
  for (size_t s = 0; s < expected.size(); ++s) {
    EXPECT_EQ(range["samples"][s]["time"].get<double>(), expected[s]);
    EXPECT_EQ(range["samples"][s], times["samples"][s]) << s;
  }
  const testing::CommandResult bad =
      testing::RunMarionette("eval '" + rig + "' --range 0:1:0 -o -");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--range 0:1:0: STEP must be positive"), std::string::npos) << bad.err;
}

TEST(EvalVerb, ExitCodesAndMessages) {
  testing::CommandResult run = testing::RunMarionette("eval");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("missing INPUT"), std::string::npos) << run.err;
  run = testing::RunMarionette("eval /nonexistent/rig.json -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("rig.json: file not found"), std::string::npos) << run.err;
  run = testing::RunMarionette("eval x.json --time abc -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--time abc"), std::string::npos) << run.err;
  run = testing::RunMarionette("eval x.json --skinning cubic -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--skinning cubic: not lbs or dqs"), std::string::npos) << run.err;
  run = testing::RunMarionette("eval x.glb --skinning dqs -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("a glTF input is evaluated as glTF says (LBS)"), std::string::npos)
      << run.err;
  run = testing::RunMarionette("eval --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("usage: marionette eval"), std::string::npos);
  if (testing::HasSharedData("seed-rigs/robot-arm.json")) {
    run = testing::RunMarionette("eval '" + testing::SharedDataPath("seed-rigs/robot-arm.json") +
                                 "' -o /nonexistent-dir/out.json");
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("out.json: cannot create a file in /nonexistent-dir"), std::string::npos)
        << run.err;
  }
}

TEST(InfoVerb, DescribesTheRobotArm) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const testing::CommandResult run =
      testing::RunMarionette("info '" + testing::SharedDataPath("seed-rigs/robot-arm.json") + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("7 bones (1 root)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("4646 vertices, 9268 triangles"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("5 tracks, 32 keys, 0 s to 6 s"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("up to 1 influence per vertex"), std::string::npos) << run.out;
  EXPECT_EQ(testing::RunMarionette("info").exit_code, 2);
  EXPECT_EQ(testing::RunMarionette("info --help").exit_code, 0);
}

TEST(InfoVerb, BeastWithoutWeightsGetsAutomaticWeights) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/beast.json");
  const testing::CommandResult run =
      testing::RunMarionette("info '" + testing::SharedDataPath("seed-rigs/beast.json") + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("22 bones"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("weights: up to 8 influences per vertex, 0 vertices without weight"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.err.find("weight file 'beast.dmat' not found"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("computed automatic skin weights (bone heat diffusion)"),
            std::string::npos)
      << run.err;
}

// The binary formats carry the JSON document's numbers: raw float64 bit for bit (read here
// through its header line), npz by numpy.load where NumPy is installed (scripts/setup.sh installs
// it); --dtype without a binary format is refused.
std::vector<double> RawFloat64(const std::string& raw, const json& header,
                               const std::string& name) {
  for (const json& a : header["arrays"]) {
    if (a["name"] != name) continue;
    std::vector<double> values(a["bytes"].get<size_t>() / sizeof(double));
    std::memcpy(values.data(),
                raw.data() + header["data_offset"].get<size_t>() + a["offset"].get<size_t>(),
                a["bytes"].get<size_t>());
    return values;
  }
  return {};
}

TEST(EvalVerb, BinaryFormatsHoldTheJsonNumbers) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string rig = testing::SharedDataPath("seed-rigs/robot-arm.json");
  const std::string dir = testing::MakeTempDir("eval-binary");
  const std::string args = "eval '" + rig + "' --time 0.25 --time 1.5 ";
  ASSERT_EQ(testing::RunMarionette(args + "-o '" + dir + "/e.json'").exit_code, 0);
  ASSERT_EQ(testing::RunMarionette(args + "-o '" + dir + "/e.raw'").exit_code, 0);
  ASSERT_EQ(testing::RunMarionette(args + "--format npz -o '" + dir + "/e.npz'").exit_code, 0);
  const json document = ReadJson(dir + "/e.json");
  std::ifstream in(dir + "/e.raw", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const json header = json::parse(raw.substr(0, raw.find('\n')));
  EXPECT_EQ(header["dtype"], "float64");
  EXPECT_EQ(header["bones"], document["bones"]);
  const std::vector<double> transforms = RawFloat64(raw, header, "bone_transforms");
  const std::vector<double> positions = RawFloat64(raw, header, "positions_0");
  std::vector<double> expected_transforms, expected_positions;
  for (const json& sample : document["samples"]) {
    for (const json& t : sample["bone_transforms"]) {
      for (const json& x : t) expected_transforms.push_back(x.get<double>());
    }
    for (const json& x : sample["positions"][0]) expected_positions.push_back(x.get<double>());
  }
  EXPECT_EQ(transforms, expected_transforms);
  EXPECT_EQ(positions, expected_positions);
  const testing::CommandResult refused =
      testing::RunMarionette(args + "--dtype float32 -o '" + dir + "/x.json'");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--dtype is for the binary formats"), std::string::npos)
      << refused.err;
  if (std::system("/usr/bin/python3 -c 'import numpy' 2>/dev/null") != 0) {
    GTEST_SKIP() << "NumPy not installed (scripts/setup.sh installs python3-numpy)";
  }
  const std::string check =
      "/usr/bin/python3 -c \"import json, numpy as n; z = n.load('" + dir +
      "/e.npz'); j = json.load(open('" + dir +
      "/e.json')); t = n.array([s['bone_transforms'] for s in j['samples']]);"
      " assert (t.reshape(z['bone_transforms'].shape) == z['bone_transforms'])"
      ".all(); assert json.loads(z['header.json'])['dtype'] == 'float64'\"";
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
}

// --precision float: the float kernels' vertices within 1e-6 × the extent of the double ones;
// refused for glTF inputs (evaluated by the specification, in double).
TEST(EvalVerb, FloatPrecisionIsWithinTheContractOfDouble) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string rig = testing::SharedDataPath("seed-rigs/robot-arm.json");
  const std::string dir = testing::MakeTempDir("eval-float");
  const std::string args = "eval '" + rig + "' --time 0.5 --time 2 ";
  ASSERT_EQ(testing::RunMarionette(args + "-o '" + dir + "/d.json'").exit_code, 0);
  ASSERT_EQ(testing::RunMarionette(args + "--precision float -o '" + dir + "/f.json'").exit_code,
            0);
  const json d = ReadJson(dir + "/d.json"), f = ReadJson(dir + "/f.json");
  double extent = 0, error = 0;
  for (size_t s = 0; s < 2; ++s) {
    const json &a = d["samples"][s]["positions"][0], &b = f["samples"][s]["positions"][0];
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      extent = std::max(extent, std::abs(a[i].get<double>()));
      error = std::max(error, std::abs(a[i].get<double>() - b[i].get<double>()));
    }
  }
  EXPECT_GT(error, 0);  // the float path ran
  EXPECT_LE(error / extent, 1e-6);
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/SimpleSkin/SimpleSkin.gltf");
  const testing::CommandResult refused =
      testing::RunMarionette("eval '" + testing::SharedDataPath("gltf/SimpleSkin/SimpleSkin.gltf") +
                             "' --precision float -o -");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--precision float takes Marionette rigs"), std::string::npos);
}

}  // namespace
}  // namespace marionette
