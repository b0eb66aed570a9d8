#include "core/io/seed_rig_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tests/core/io/reader_test_files.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

using Json = nlohmann::json;
using testing::WriteTestFile;

// ---- A small hand-written rig ----

const char kPly[] =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
    "property double z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n0 1 0\n0 1.5 0\n0 2 0.5\n3 0 1 2\n3 1 3 2\n";
// 2 columns (bones 1 and 2), 4 rows, column by column.
const char kDmat[] = "2 4\n1\n1\n0.25\n0\n0\n0\n0.75\n1\n";

Json Identity() { return Json::parse("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"); }

// Rotation by +90 degrees about z, then a translation by (0, ty, 0).
Json QuarterTurn(double ty) {
  return Json::array({Json::array({0, -1, 0, 0}), Json::array({1, 0, 0, ty}),
                      Json::array({0, 0, 1, 0}), Json::array({0, 0, 0, 1})});
}

Json BaseRig() {
  Json rig;
  rig["model"] = {{"file", "rig.ply"}};
  rig["weights"] = {{"file", "rig.dmat"}};
  rig["bones"] = Json::array();
  rig["bones"].push_back({{"name", "hip"},
                          {"parent_id", -1},
                          {"weight_id", -1},
                          {"length", 0},
                          {"rest_T", Identity()},
                          {"xzx_min", {0, 0, 0}},
                          {"xzx_max", {0, 0, 0}}});
  rig["bones"].push_back({{"parent_id", 0},
                          {"weight_id", 0},
                          {"length", 1.5},
                          {"rest_T", QuarterTurn(0)},
                          {"xzx_min", {-180, -90, 0}},
                          {"xzx_max", {180, 90, 0}}});
  rig["bones"].push_back({{"parent_id", 1},
                          {"weight_id", 1},
                          {"length", 0.5},
                          {"rest_T", QuarterTurn(1.5)},
                          {"xzx_min", {-10, -20, -30}},
                          {"xzx_max", {10, 20, 30}}});
  rig["fk_animation"] = Json::parse(R"([
      {"bone_id": 2, "keys": [{"t": 0, "xzx": [0, 0, 0]}, {"t": 0.5, "xzx": [10, -20, 30]},
                              {"t": 2, "xzx": [0, 0, -360]}]},
      {"bone_id": 1, "keys": [{"t": 1, "xzx": [0, 45, 0]}]}])");
  rig["ik_constraints"] = {2, 1};
  return rig;
}

class SeedRigReaderTest : public ::testing::Test {
 protected:
  // Writes the rig's files (rig.ply and rig.dmat unless overridden) and reads rig.json.
  Result<RigFile> Read(const std::string& json_text,
                       const std::map<std::string, std::string>& files = {}) {
    std::map<std::string, std::string> all = {{"rig.ply", kPly}, {"rig.dmat", kDmat}};
    for (const auto& [name, content] : files) all[name] = content;
    for (const auto& [name, content] : all) WriteTestFile(dir_, name, content);
    return ReadSeedRig(WriteTestFile(dir_, "rig.json", json_text));
  }
  std::string dir_ = testing::MakeTempDir("seed-rig");
};

TEST_F(SeedRigReaderTest, ReadsEveryPart) {
  const Result<RigFile> seed = Read(BaseRig().dump());
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  const rig::Skeleton& skeleton = seed->rig.skeleton;
  EXPECT_EQ(seed->rig.name, "rig");
  ASSERT_EQ(skeleton.size(), 3);
  EXPECT_EQ(skeleton.bone(0).name, "hip");
  EXPECT_EQ(skeleton.bone(1).name, "bone_1");
  EXPECT_EQ(skeleton.bone(2).parent, 1);
  EXPECT_EQ(skeleton.bone(2).length, 0.5);
  EXPECT_EQ(skeleton.bone(2).weight_column, 1);
  EXPECT_EQ(skeleton.bone(0).weight_column, -1);
  EXPECT_EQ(skeleton.bone(2).xzx_min, Vec3(-10, -20, -30));
  EXPECT_EQ(skeleton.bone(2).xzx_max, Vec3(10, 20, 30));
  Eigen::Matrix4d rest;
  rest << 0, -1, 0, 0, 1, 0, 0, 1.5, 0, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_EQ(skeleton.bone(2).rest_T.matrix(), rest);
  // The tip of bone 2 at rest: rest_T * (0.5, 0, 0) = (0, 2, 0).
  EXPECT_EQ(skeleton.bone(2).rest_T * Vec3(0.5, 0, 0), Vec3(0, 2, 0));

  ASSERT_EQ(seed->rig.mesh.vertex_count(), 4);
  ASSERT_EQ(seed->rig.mesh.triangle_count(), 2);
  EXPECT_EQ(seed->rig.mesh.vertices.row(3), Eigen::RowVector3d(0, 2, 0.5));

  const rig::SkinWeights& weights = seed->rig.weights;
  ASSERT_EQ(weights.vertex_count(), 4);
  ASSERT_EQ(weights.max_influences(), 2);
  ASSERT_EQ(weights.influence_count(0), 1);  // zeros are not stored
  EXPECT_EQ(weights.bones(0)[0], 1);
  EXPECT_EQ(weights.weights(0)[0], 1.0);
  ASSERT_EQ(weights.influence_count(2), 2);  // in bone order, as written
  EXPECT_EQ(weights.bones(2)[0], 1);
  EXPECT_EQ(weights.weights(2)[0], 0.25);
  EXPECT_EQ(weights.bones(2)[1], 2);
  EXPECT_EQ(weights.weights(2)[1], 0.75);
  EXPECT_EQ(weights.HeaviestBone(3), 2);

  const animation::Clip& clip = seed->clip;
  EXPECT_EQ(clip.name, "rig");
  ASSERT_EQ(clip.tracks.size(), 2u);
  EXPECT_EQ(clip.tracks[0].bone, 2);
  ASSERT_EQ(clip.tracks[0].keys.size(), 3u);
  EXPECT_EQ(clip.tracks[0].keys[1].time, 0.5);
  EXPECT_EQ(clip.tracks[0].keys[1].xzx, Vec3(10, -20, 30));
  EXPECT_EQ(clip.tracks[0].keys[2].xzx, Vec3(0, 0, -360));
  EXPECT_EQ(clip.tracks[1].bone, 1);
  ASSERT_EQ(clip.tracks[1].keys.size(), 1u);
  EXPECT_EQ(clip.tracks[1].keys[0].xzx, Vec3(0, 45, 0));
  EXPECT_EQ(rig::HandleBones(seed->ik_handles), (std::vector<int>{2, 1}));
  EXPECT_TRUE(seed->warnings.empty());
}

TEST_F(SeedRigReaderTest, ReorderedBonesMapFileIndices) {
  Json rig = BaseRig();
  // File order: [bone 2, bone 1, root]: the skeleton reorders them to root, bone 1, bone 2.
  rig["bones"] = Json::array({rig["bones"][2], rig["bones"][1], rig["bones"][0]});
  rig["bones"][0]["parent_id"] = 1;
  rig["bones"][1]["parent_id"] = 2;
  rig["bones"][2]["parent_id"] = -1;
  rig["fk_animation"] = Json::parse(R"([{"bone_id": 0, "keys": [{"t": 0, "xzx": [1, 2, 3]}]}])");
  rig["ik_constraints"] = 0;
  const Result<RigFile> seed = Read(rig.dump());
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  const rig::Skeleton& skeleton = seed->rig.skeleton;
  ASSERT_EQ(skeleton.size(), 3);
  EXPECT_EQ(skeleton.bone(0).name, "hip");
  EXPECT_EQ(skeleton.source_index(0), 2);
  EXPECT_EQ(skeleton.bone(2).length, 0.5);  // file bone 0
  ASSERT_EQ(seed->clip.tracks.size(), 1u);
  EXPECT_EQ(seed->clip.tracks[0].bone, 2);
  EXPECT_EQ(rig::HandleBones(seed->ik_handles), std::vector<int>{2});
  // Vertex 3 is weighted fully to weight column 1, the file's bone 0 = skeleton bone 2.
  EXPECT_EQ(seed->rig.weights.HeaviestBone(3), 2);
}

TEST_F(SeedRigReaderTest, MissingWeightFileIsAWarning) {
  Json rig = BaseRig();
  rig["weights"]["file"] = "absent.dmat";
  const Result<RigFile> seed = Read(rig.dump());
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_FALSE(seed->rig.has_weights());
  EXPECT_TRUE(seed->rig.has_mesh());
  ASSERT_EQ(seed->warnings.size(), 1u);
  EXPECT_EQ(seed->warnings[0],
            "rig.json: weights.file: weight file 'absent.dmat' not found; the rig has no skin "
            "weights");
}

TEST_F(SeedRigReaderTest, NoModelNoWeightsNoAnimation) {
  Json rig = BaseRig();
  rig.erase("model");
  rig.erase("weights");
  rig.erase("fk_animation");
  rig.erase("ik_constraints");
  const Result<RigFile> seed = Read(rig.dump());
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_EQ(seed->rig.skeleton.size(), 3);
  EXPECT_FALSE(seed->rig.has_mesh());
  EXPECT_FALSE(seed->rig.has_weights());
  EXPECT_TRUE(seed->clip.tracks.empty());
  EXPECT_TRUE(rig::HandleBones(seed->ik_handles).empty());
}

TEST_F(SeedRigReaderTest, ModelInASubfolder) {
  Json rig = BaseRig();
  rig["model"]["file"] = "meshes/rig.ply";
  rig.erase("weights");
  std::filesystem::create_directories(dir_ + "/meshes");
  WriteTestFile(dir_ + "/meshes", "rig.ply", kPly);
  const Result<RigFile> seed = Read(rig.dump(), {{"rig.ply", "not a ply"}});
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_EQ(seed->rig.mesh.vertex_count(), 4);
}

// ---- Bad seed rigs ----

using FileMap = std::map<std::string, std::string>;

struct BadSeed {
  BadSeed(std::string test_name, std::function<void(Json&)> mutation, FileMap replacements,
          FileMap file_overrides, std::string expected_text, std::string whole_text = "")
      : name(std::move(test_name)),
        mutate(std::move(mutation)),
        replace(std::move(replacements)),
        files(std::move(file_overrides)),
        expected(std::move(expected_text)),
        text(std::move(whole_text)) {}

  std::string name;
  std::function<void(Json&)> mutate;  // applied to BaseRig()
  FileMap replace;                    // text replacements in the dumped JSON
  FileMap files;                      // rig.ply / rig.dmat overrides, extra files
  std::string expected;               // substring of the error message
  std::string text;                   // when not empty: the whole rig.json
};

std::vector<BadSeed> BadSeeds() {
  const auto none = [](Json&) {};
  return {
      {"syntax",
       none,
       {},
       {},
       "rig.json: line 3, column 1 (in bones[0]): syntax error",
       "{\"bones\": [\n  {\"parent_id\": -1,\n}]}"},
      {"top_level_array", none, {}, {}, "rig.json: expected an object with \"bones\"", "[]"},
      {"missing_bones", [](Json& j) { j.erase("bones"); }, {}, {}, "rig.json: bones: missing"},
      {"bones_not_array",
       [](Json& j) {
         j["bones"] = {{"a", 1}};
       },
       {},
       {},
       "rig.json: bones: not an array (got an object)"},
      {"missing_rest_T",
       [](Json& j) { j["bones"][1].erase("rest_T"); },
       {},
       {},
       "rig.json: bones[1].rest_T: missing"},
      {"missing_parent",
       [](Json& j) { j["bones"][2].erase("parent_id"); },
       {},
       {},
       "rig.json: bones[2].parent_id: missing"},
      {"rest_T_three_rows",
       [](Json& j) { j["bones"][1]["rest_T"].erase(3); },
       {},
       {},
       "rig.json: bones[1].rest_T: expected an array of 4 elements, got 3"},
      {"rest_T_short_row",
       [](Json& j) { j["bones"][1]["rest_T"][2].erase(0); },
       {},
       {},
       "rig.json: bones[1].rest_T[2]: expected an array of 4 elements, got 3"},
      {"string_in_rest_T",
       [](Json& j) { j["bones"][2]["rest_T"][1][2] = "0"; },
       {},
       {},
       "rig.json: bones[2].rest_T[1][2]: not a number (got a string)"},
      {"null_length",
       [](Json& j) { j["bones"][2]["length"] = nullptr; },
       {},
       {},
       "rig.json: bones[2].length: not a number (got null)"},
      {"string_limit",
       [](Json& j) { j["bones"][1]["xzx_max"][0] = "NaN"; },
       {},
       {},
       "rig.json: bones[1].xzx_max[0]: not a number (got a string)"},
      {"overflow_to_inf",
       [](Json& j) { j["bones"][1]["rest_T"][0][3] = 12345.5; },
       {{"12345.5", "1e999"}},
       {},
       "(in bones[1].rest_T[0]): number overflow parsing '1e999'"},
      {"fractional_parent",
       [](Json& j) { j["bones"][1]["parent_id"] = 0.5; },
       {},
       {},
       "rig.json: bones[1].parent_id: not an integer (got 0.5)"},
      {"parent_out_of_range",
       [](Json& j) { j["bones"][1]["parent_id"] = 7; },
       {},
       {},
       "rig.json: bones[1]: parent 7 out of range [-1, 3)"},
      {"parent_cycle",
       [](Json& j) { j["bones"][0]["parent_id"] = 2; },
       {},
       {},
       "rig.json: bones[0]: cycle in the parent chain"},
      {"non_rigid_rest_T",
       [](Json& j) { j["bones"][2]["rest_T"][0][1] = -2; },
       {},
       {},
       "rig.json: bones[2]: rest_T is not rigid"},
      {"stiffness_above_one",
       [](Json& j) {
         j["bones"][1]["stiffness"] = {0, 1.5, 0};
       },
       {},
       {},
       "rig.json: bones[1].stiffness: each stiffness must be in [0, 1]"},
      {"stiffness_short",
       [](Json& j) {
         j["bones"][1]["stiffness"] = {0, 1};
       },
       {},
       {},
       "rig.json: bones[1].stiffness: "},
      {"preferred_not_numbers",
       [](Json& j) {
         j["bones"][2]["preferred_xzx"] = {0, "ninety", 0};
       },
       {},
       {},
       "rig.json: bones[2].preferred_xzx[1]: not a number (got a string)"},
      {"limits_reversed",
       [](Json& j) { j["bones"][1]["xzx_min"][1] = 100; },
       {},
       {},
       "rig.json: bones[1]: xzx_min is above xzx_max"},
      {"bad_weight_id",
       [](Json& j) { j["bones"][1]["weight_id"] = -2; },
       {},
       {},
       "rig.json: bones[1].weight_id: must be -1 (no weights) or a column index"},
      {"duplicate_name",
       [](Json& j) { j["bones"][2]["name"] = "hip"; },
       {},
       {},
       "rig.json: bones[2]: duplicate bone name \"hip\""},
      {"name_not_string",
       [](Json& j) { j["bones"][2]["name"] = 3; },
       {},
       {},
       "rig.json: bones[2].name: not a string (got a number)"},
      {"weight_column_missing",
       [](Json& j) { j["bones"][2]["weight_id"] = 5; },
       {},
       {},
       "rig.dmat: bones[2]: weight_id 5 but the weight matrix has only 2 columns"},
      {"dmat_rows_not_vertices",
       none,
       {},
       {{"rig.dmat", "2 3\n1 1 0\n0 0 1\n"}},
       "rig.dmat: 3 rows but the mesh has 4 vertices"},
      {"dmat_malformed",
       none,
       {},
       {{"rig.dmat", "2 4\n1\n1\nzero\n"}},
       "rig.dmat: line 4: value 'zero' is not a number"},
      {"dmat_nan_weight",
       none,
       {},
       {{"rig.dmat", "2 4\n1\n1\nnan\n0\n0\n0\n0.75\n1\n"}},
       "rig.dmat: line 4: value 'nan' is not finite"},
      {"dmat_infinite_weight",
       none,
       {},
       {{"rig.dmat", "2 4\n1\n1\n0\n0\n0\n0\n-inf\n1\n"}},
       "rig.dmat: line 8: value '-inf' is not finite"},
      {"model_file_missing",
       [](Json& j) { j["model"]["file"] = "nothere.ply"; },
       {},
       {},
       "rig.json: model.file: mesh file 'nothere.ply' not found"},
      {"model_without_file",
       [](Json& j) { j["model"] = Json::object(); },
       {},
       {},
       "rig.json: model.file: missing"},
      {"model_ply_malformed",
       none,
       {},
       {{"rig.ply", "ply\nformat ascii 1.0\nend_header\n"}},
       "rig.ply: header: no 'vertex' element"},
      {"fk_bone_out_of_range",
       [](Json& j) { j["fk_animation"][0]["bone_id"] = 3; },
       {},
       {},
       "rig.json: fk_animation[0].bone_id: bone 3 out of range [0, 3)"},
      {"fk_bone_negative",
       [](Json& j) { j["fk_animation"][1]["bone_id"] = -1; },
       {},
       {},
       "rig.json: fk_animation[1].bone_id: bone -1 out of range [0, 3)"},
      {"fk_bone_twice",
       [](Json& j) { j["fk_animation"][1]["bone_id"] = 2; },
       {},
       {},
       "rig.json: fk_animation[1].bone_id: bone listed twice in fk_animation"},
      {"key_times_not_increasing",
       [](Json& j) { j["fk_animation"][0]["keys"][2]["t"] = 0.5; },
       {},
       {},
       "rig.json: fk_animation[0].keys[2].t: key times must be strictly increasing (0.5 after "
       "0.5)"},
      {"key_time_string",
       [](Json& j) { j["fk_animation"][0]["keys"][1]["t"] = "1"; },
       {},
       {},
       "rig.json: fk_animation[0].keys[1].t: not a number (got a string)"},
      {"key_xzx_short",
       [](Json& j) {
         j["fk_animation"][0]["keys"][0]["xzx"] = {1, 2};
       },
       {},
       {},
       "rig.json: fk_animation[0].keys[0].xzx: expected an array of 3 elements, got 2"},
      {"keys_missing",
       [](Json& j) { j["fk_animation"][1].erase("keys"); },
       {},
       {},
       "rig.json: fk_animation[1].keys: missing"},
      {"ik_out_of_range",
       [](Json& j) {
         j["ik_constraints"] = {2, 9};
       },
       {},
       {},
       "rig.json: ik_constraints[1]: bone 9 out of range [0, 3)"},
      {"ik_not_integer",
       [](Json& j) { j["ik_constraints"] = "2"; },
       {},
       {},
       "rig.json: ik_constraints: not an integer (got a string)"},
      // Found while writing fuzz_seed_rig: the weights were read from any existing path, and a
      // device never ends (the harness ran out of memory reading /dev/zero).
      {"weights_file_is_a_device",
       [](Json& j) { j["weights"]["file"] = "/dev/zero"; },
       {},
       {},
       "rig.json: weights.file: weight file 'zero' is not a regular file"},
      {"ik_twice",
       [](Json& j) {
         j["ik_constraints"] = {1, 1};
       },
       {},
       {},
       "rig.json: ik_constraints[1]: bone listed twice in ik_constraints"},
  };
}

class SeedRigReaderBadInput : public ::testing::TestWithParam<BadSeed> {};

TEST_P(SeedRigReaderBadInput, FailsWithFileAndPath) {
  const BadSeed& bad = GetParam();
  std::string text = bad.text;
  if (text.empty()) {
    Json rig = BaseRig();
    bad.mutate(rig);
    text = rig.dump();
    for (const auto& [from, to] : bad.replace) {
      const size_t at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    }
  }
  const std::string dir = testing::MakeTempDir("seed-bad");
  std::map<std::string, std::string> files = {{"rig.ply", kPly}, {"rig.dmat", kDmat}};
  for (const auto& [name, content] : bad.files) files[name] = content;
  for (const auto& [name, content] : files) WriteTestFile(dir, name, content);
  const Result<RigFile> seed = ReadSeedRig(WriteTestFile(dir, "rig.json", text));
  ASSERT_FALSE(seed.ok());
  const std::string& message = seed.error().message;
  const bool names_a_file = message.rfind("rig.json: ", 0) == 0 ||
                            message.rfind("rig.dmat: ", 0) == 0 ||
                            message.rfind("rig.ply: ", 0) == 0;
  EXPECT_TRUE(names_a_file) << message;
  EXPECT_NE(message.find(bad.expected), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << bad.expected;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, SeedRigReaderBadInput, ::testing::ValuesIn(BadSeeds()),
                         [](const ::testing::TestParamInfo<BadSeed>& param_info) {
                           return param_info.param.name;
                         });

TEST_F(SeedRigReaderTest, EveryPrefixOfTheJsonFailsCleanly) {
  const std::string text = BaseRig().dump();
  ASSERT_TRUE(Read(text).ok());
  for (size_t size = 0; size < text.size(); ++size) {
    const Result<RigFile> seed = Read(text.substr(0, size));
    ASSERT_FALSE(seed.ok()) << "prefix of " << size << " characters";
    EXPECT_EQ(seed.error().message.rfind("rig.json: line 1, column ", 0), 0u)
        << seed.error().message;
  }
}

TEST(SeedRigReader, MissingJsonFile) {
  const Result<RigFile> seed = ReadSeedRig(testing::MakeTempDir("seed") + "/gone.json");
  ASSERT_FALSE(seed.ok());
  EXPECT_EQ(seed.error().message, "gone.json: file not found");
}

}  // namespace
}  // namespace marionette::io
