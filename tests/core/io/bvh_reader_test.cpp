#include "core/io/bvh_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/bad_file.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

// Hips (root, 6 channels, Z X Y rotation order) -> Chest (3 channels, X Z Y) -> End Site, and a
// second child of the hips, Leg, without channels. Three frames at 30 fps.
constexpr const char* kBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 10 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Chest
  {
    OFFSET 0 5 0
    CHANNELS 3 Xrotation Zrotation Yrotation
    End Site
    {
      OFFSET 0 4 0
    }
  }
  JOINT Leg
  {
    OFFSET 2 -1 0
    CHANNELS 0
    End Site
    {
      OFFSET 0 -8 0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.0333333
0 0 0 0 0 0 0 0 0
1 2 3 90 0 0 0 0 0
0 0 0 90 90 0 90 90 0
)";

Vec3 Global(const BvhFile& bvh, int joint, int frame, const Vec3& local_point) {
  Affine global = Affine::Identity();
  std::vector<int> chain;
  for (int j = joint; j >= 0; j = bvh.joints[static_cast<size_t>(j)].parent) chain.push_back(j);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    global = global * BvhLocalTransform(bvh, *it, frame);
  }
  return global * local_point;
}

TEST(BvhReader, ReadsTheHierarchyAndTheFrames) {
  Result<BvhFile> bvh = ParseBvh(kBvh, "walk.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  ASSERT_EQ(bvh->joints.size(), 3u);
  EXPECT_EQ(bvh->joints[0].name, "Hips");
  EXPECT_EQ(bvh->joints[1].name, "Chest");
  EXPECT_EQ(bvh->joints[2].name, "Leg");
  EXPECT_EQ(bvh->joints[0].parent, -1);
  EXPECT_EQ(bvh->joints[1].parent, 0);
  EXPECT_EQ(bvh->joints[2].parent, 0);
  EXPECT_EQ(bvh->joints[2].offset, Vec3(2, -1, 0));
  EXPECT_EQ(bvh->joints[0].channels.size(), 6u);
  EXPECT_EQ(bvh->joints[1].channels[1], BvhChannel::kZrotation);
  EXPECT_EQ(bvh->joints[1].first_channel, 6);
  EXPECT_EQ(bvh->joints[2].first_channel, 9);
  EXPECT_FALSE(bvh->joints[0].end_site.has_value());
  EXPECT_EQ(*bvh->joints[1].end_site, Vec3(0, 4, 0));
  EXPECT_EQ(bvh->channel_count, 9);
  EXPECT_DOUBLE_EQ(bvh->frame_time, 0.0333333);
  ASSERT_EQ(bvh->frames.rows(), 3);
  EXPECT_EQ(bvh->frames(1, 2), 3);
  EXPECT_EQ(bvh->frames(2, 7), 90);
}

TEST(BvhReader, LocalTransformsFollowTheChannelOrder) {
  const BvhFile bvh = std::move(ParseBvh(kBvh, "walk.bvh").value());
  // Frame 0, rest: joints at their summed offsets.
  EXPECT_TRUE(Global(bvh, 1, 0, Vec3::Zero()).isApprox(Vec3(0, 15, 0)));
  EXPECT_TRUE(Global(bvh, 1, 0, Vec3(0, 4, 0)).isApprox(Vec3(0, 19, 0)));
  // Frame 1: the root moves by (1, 2, 3) and turns 90° about z: the chest, 5 up from the hips,
  // swings to −x: (1, 12, 3) + Rz(90°)(0, 5, 0) = (−4, 12, 3).
  EXPECT_LE((Global(bvh, 1, 1, Vec3::Zero()) - Vec3(-4, 12, 3)).norm(), 1e-12);
  // Frame 2: the hips rotate Rz(90)·Rx(90) (listed Z then X); the chest Rx(90)·Rz(90) (listed X
  // then Z). The end site (0, 4, 0) in the chest: Rx(90)Rz(90)(0,4,0) = Rx(90)(−4,0,0) = (−4,0,0);
  // plus the chest's offset, (−4, 5, 0) in the hips; Rz(90)Rx(90)(−4,5,0) = Rz(90)(−4,0,5) =
  // (0,−4,5); plus the hips at (0, 10, 0): (0, 6, 5). The other order would give a different
  // point: Rx(90)Rz(90)(−4,5,0) = Rx(90)(−5,−4,0) = (−5,0,−4).
  EXPECT_LE((Global(bvh, 1, 2, Vec3(0, 4, 0)) - Vec3(0, 6, 5)).norm(), 1e-12);
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// kBvh with one defect, and the whole one-line message it must give.
struct BadText {
  std::string name;      // the test's name
  std::string from;      // the first occurrence of this in kBvh ...
  std::string to;        // ... is replaced by this, unless `cut`
  bool cut = false;      // the file ends just before `from`
  std::string expected;  // the whole message
};

void PrintTo(const BadText& bad, std::ostream* out) { *out << bad.name; }

std::string BadTextName(const ::testing::TestParamInfo<BadText>& info) { return info.param.name; }

// `count` joints, each inside the one before: "JOINT n1 { OFFSET 0 0 0 CHANNELS 0" per line.
std::string NestedJoints(int count) {
  std::string text;
  for (int k = 1; k <= count; ++k) {
    text += "JOINT n" + std::to_string(k) + " { OFFSET 0 0 0 CHANNELS 0\n";
  }
  return text;
}

std::vector<BadText> BadTexts() {
  return {
      // Found with fuzz_bvh on a crafted input: the frames were allocated from "Frames:" before
      // any was read (144 GB here).
      {"frame_count_beyond_the_file", "Frames: 3", "Frames: 2000000000", false,
       "bad.bvh: line 30: the file ends after 3 of 2000000000 frames"},
      // Found with fuzz_bvh on a crafted input deeper than its own inputs reach: one recursion
      // per level overflowed the stack at 40000 levels. n1 is at depth 2 (below Hips), n256 at 257.
      {"joints_nested_too_deep", "  JOINT Leg", NestedJoints(256), false,
       "bad.bvh: line 270: joint \"n256\" is nested more than 256 joints deep"},
      {"frame_with_too_few_values", "1 2 3 90 0 0 0 0 0", "1 2 3 90 0 0 0 0", false,
       "bad.bvh: line 29: frame 1 has 8 values, expected 9 (one per channel)"},
      {"nan_value", "1 2 3 90 0 0 0 0 0", "1 2 3 90 0 nan 0 0 0", false,
       "bad.bvh: line 29: frame 1, value 5: not a finite number (\"nan\")"},
      {"unknown_channel", "Xrotation Zrotation Yrotation", "Xrotation Wrotation Yrotation", false,
       "bad.bvh: line 9: unknown channel \"Wrotation\""},
      {"channel_count_mismatch", "CHANNELS 3 Xrotation", "CHANNELS 4 Xrotation", false,
       "bad.bvh: line 9: CHANNELS 4 lists 3 channel names"},
      {"duplicate_joint_name", "JOINT Leg", "JOINT Chest", false,
       "bad.bvh: line 15: a second joint named \"Chest\""},
      {"fewer_frames_than_declared", "Frames: 3", "Frames: 4", false,
       "bad.bvh: line 30: the file ends after 3 of 4 frames"},
      {"more_frames_than_declared", "Frames: 3", "Frames: 2", false,
       "bad.bvh: line 30: more frames than \"Frames: 2\" says"},
      {"zero_frame_time", "Frame Time: 0.0333333", "Frame Time: 0", false,
       "bad.bvh: line 27: Frame Time: needs a number of seconds > 0"},
      {"ends_inside_a_joint", "  JOINT Leg", "", true,
       "bad.bvh: line 14: unexpected end of the file inside joint \"Hips\""},
      {"misspelt_hierarchy", "HIERARCHY", "HIERARCHIE", false,
       "bad.bvh: line 1: expected HIERARCHY (got \"HIERARCHIE\")"},
      {"offset_not_a_number", "OFFSET 0 5 0", "OFFSET 0 five 0", false,
       "bad.bvh: line 8: OFFSET needs 3 finite numbers"},
      {"misspelt_motion", "MOTION", "MOTIONS", false,
       "bad.bvh: line 25: expected ROOT or MOTION (got \"MOTIONS\")"},
      {"empty_file", "HIERARCHY", "", true,
       "bad.bvh: line 1: unexpected end of the file: expected HIERARCHY"},
  };
}

class BvhReaderBadText : public ::testing::TestWithParam<BadText> {};

// Each defect gives its whole one-line message, which names the line.
TEST_P(BvhReaderBadText, FailsWithTheExpectedMessage) {
  const BadText& bad = GetParam();
  std::string text = kBvh;
  const size_t at = text.find(bad.from);
  ASSERT_NE(at, std::string::npos) << bad.from;
  if (bad.cut) {
    text.resize(at);
  } else {
    text.replace(at, bad.from.size(), bad.to);
  }
  const Result<BvhFile> bvh = ParseBvh(text, "bad.bvh");
  ASSERT_FALSE(bvh.ok()) << "accepted:\n" << text;
  EXPECT_EQ(bvh.error().message, bad.expected);
}

INSTANTIATE_TEST_SUITE_P(BvhText, BvhReaderBadText, ::testing::ValuesIn(BadTexts()), BadTextName);

TEST(BvhReader, ReadsAFileAndNamesItInErrors) {
  const std::string dir = testing::MakeTempDir("bvh");
  std::ofstream(dir + "/walk.bvh") << kBvh;
  Result<BvhFile> bvh = ReadBvh(dir + "/walk.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  EXPECT_EQ(bvh->frames.rows(), 3);
  std::ofstream(dir + "/short.bvh") << Replace(kBvh, "Frames: 3", "Frames: 5");
  Result<BvhFile> bad = ReadBvh(dir + "/short.bvh");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("short.bvh: line ", 0), 0u) << bad.error().message;
}

// The corpus in tests/data/bvh (its README.md says what each file holds).
std::string Corpus(const std::string& name) {
  return std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/" + name;
}

TEST(BvhReader, CorpusFiles) {
  Result<BvhFile> valid = ReadBvh(Corpus("valid.bvh"));
  ASSERT_TRUE(valid.ok()) << valid.error().message;
  EXPECT_LE((Global(*valid, 1, 0, Vec3(0, 0.5, 0)) - Vec3(0, 2, 0)).norm(), 1e-12);
  // Frame 1: root at (0, 1, 1); the spine, 0.5 up, turns 90° about z: its end site (0, 0.5, 0)
  // goes to (−0.5, 0, 0), so (0, 1.5, 1) + (−0.5, 0, 0).
  EXPECT_LE((Global(*valid, 1, 1, Vec3(0, 0.5, 0)) - Vec3(-0.5, 1.5, 1)).norm(), 1e-12);
}

// The bad files of the corpus, each with the whole message it must give.
using testing::BadFile;  // files in tests/data/bvh
using testing::BadFileName;

std::vector<BadFile> BadFiles() {
  return {
      {"wrong_channel_count.bvh",
       "wrong_channel_count.bvh: line 20: frame 1 has 8 values, expected 9 (one per channel)"},
      {"nan_key.bvh", "nan_key.bvh: line 20: frame 1, value 6: not a finite number (\"nan\")"},
      {"truncated.bvh", "truncated.bvh: line 9: unexpected end of the file inside joint \"Spine\""},
  };
}

class BvhReaderBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BvhReaderBadFile, FailsWithTheExpectedMessage) {
  const Result<BvhFile> bvh = ReadBvh(Corpus(GetParam().file));
  ASSERT_FALSE(bvh.ok()) << GetParam().file;
  EXPECT_EQ(bvh.error().message, GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(BvhCorpus, BvhReaderBadFile, ::testing::ValuesIn(BadFiles()), BadFileName);

}  // namespace
}  // namespace marionette::io
