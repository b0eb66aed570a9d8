#include "core/io/pose_file_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/core/io/reader_test_files.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

using testing::BadInput;
using testing::WriteTestFile;

TEST(PoseFileReader, ReadsAnArrayOfAngles) {
  const std::string dir = testing::MakeTempDir("pose");
  const std::string path =
      WriteTestFile(dir, "pose.json", "[[0, 0, 0], [-90, 12.5, 1e2], [1, 2, 3]]");
  const Result<std::vector<Vec3>> pose = ReadPoseFile(path, 3);
  ASSERT_TRUE(pose.ok()) << pose.error().message;
  ASSERT_EQ(pose->size(), 3u);
  EXPECT_EQ((*pose)[0], Vec3(0, 0, 0));
  EXPECT_EQ((*pose)[1], Vec3(-90, 12.5, 100));
  EXPECT_EQ((*pose)[2], Vec3(1, 2, 3));
}

TEST(PoseFileReader, ParsePoseFileReadsTextInMemory) {
  const Result<std::vector<Vec3>> pose = ParsePoseFile("{\"pose\": [[1, 2, 3]]}", "p.json", 1);
  ASSERT_TRUE(pose.ok()) << pose.error().message;
  ASSERT_EQ(pose->size(), 1u);
  EXPECT_EQ((*pose)[0], Vec3(1, 2, 3));
  const Result<std::vector<Vec3>> bad = ParsePoseFile("[[1, 2]]", "p.json", 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("p.json: [0]", 0), 0u) << bad.error().message;
}

TEST(PoseFileReader, ReadsThePoseMemberOfAnObject) {
  const std::string dir = testing::MakeTempDir("pose");
  const std::string path = WriteTestFile(
      dir, "ik.json", R"({"format": "marionette-ik", "pose": [[0, -360, 0.25], [5, 6, 7]]})");
  const Result<std::vector<Vec3>> pose = ReadPoseFile(path, 2);
  ASSERT_TRUE(pose.ok()) << pose.error().message;
  ASSERT_EQ(pose->size(), 2u);
  EXPECT_EQ((*pose)[0], Vec3(0, -360, 0.25));
  EXPECT_EQ((*pose)[1], Vec3(5, 6, 7));
}

TEST(PoseFileReader, EmptyPoseForNoBones) {
  const std::string dir = testing::MakeTempDir("pose");
  const Result<std::vector<Vec3>> pose = ReadPoseFile(WriteTestFile(dir, "p.json", "[]"), 0);
  ASSERT_TRUE(pose.ok()) << pose.error().message;
  EXPECT_TRUE(pose->empty());
}

std::vector<BadInput> BadPoseInputs() {
  const std::string two = "[1, 2, 3], [4, 5, 6]";
  return {
      {"too_few", "[" + two + "]", "bad.json: expected 3 rotations (one per bone), got 2"},
      {"too_many", "[" + two + ", [0, 0, 0], [0, 0, 0]]", "expected 3 rotations"},
      {"wrong_count_in_object", "{\"pose\": [" + two + "]}",
       "bad.json: pose: expected 3 rotations (one per bone), got 2"},
      {"short_entry", "[" + two + ", [1, 2]]", "bad.json: [2]: expected an array of 3 elements"},
      {"entry_not_array", "[" + two + ", 7]", "bad.json: [2]: not an array (got a number)"},
      {"string_angle", "[" + two + ", [1, \"2\", 3]]",
       "bad.json: [2][1]: not a number (got a string)"},
      {"null_angle", "[[null, 0, 0], [4, 5, 6], [0, 0, 0]]",
       "bad.json: [0][0]: not a number (got null)"},
      {"nan_token", "[" + two + ", [NaN, 0, 0]]", "bad.json: line 1, column"},
      {"overflow", "[" + two + ", [1e999, 0, 0]]",
       "bad.json: line 1, column 29 (in [2]): number overflow parsing '1e999'"},
      {"object_in_object", "{\"pose\": {\"a\": 1}}",
       "bad.json: pose: not an array (got an object)"},
      {"no_pose_member", "{\"angles\": []}", "bad.json: pose: missing"},
      {"top_level_number", "42", "bad.json: expected an array of [theta1, theta2, theta3]"},
      {"syntax", "[[1, 2, 3],\n [4, 5, 6]\n [7, 8, 9]]", "bad.json: line 3, column 2"},
      {"empty", "", "bad.json: line 1, column 1"},
  };
}

class PoseFileReaderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(PoseFileReaderBadInput, FailsWithFileAndIndex) {
  const std::string dir = testing::MakeTempDir("pose-bad");
  const Result<std::vector<Vec3>> pose =
      ReadPoseFile(WriteTestFile(dir, "bad.json", GetParam().content), 3);
  ASSERT_FALSE(pose.ok());
  const std::string& message = pose.error().message;
  EXPECT_NE(message.find(GetParam().expected), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << GetParam().expected;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, PoseFileReaderBadInput, ::testing::ValuesIn(BadPoseInputs()),
                         testing::BadInputName);

TEST(PoseFileReader, MissingFile) {
  const Result<std::vector<Vec3>> pose =
      ReadPoseFile(testing::MakeTempDir("pose") + "/gone.json", 2);
  ASSERT_FALSE(pose.ok());
  EXPECT_EQ(pose.error().message, "gone.json: file not found");
}

}  // namespace
}  // namespace marionette::io
