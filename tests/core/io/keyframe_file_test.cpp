#include "core/io/keyframe_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/seed_rig_reader.h"
#include "tests/core/io/reader_test_files.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

namespace fs = std::filesystem;
using animation::Interpolation;
using animation::Key;
using animation::Track;
using testing::MakeBone;
using testing::WriteTestFile;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int EntryCount(const std::string& dir) {
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  return entries;
}

// hip -> thigh -> knee "L" (a name that needs escaping), and a second root "tail"; rest
// transforms with awkward numbers (a 30° turn, 0.1 offsets).
rig::Skeleton MakeLeg() {
  const Mat3 turn = Eigen::AngleAxisd(std::numbers::pi / 6, Vec3::UnitZ()).toRotationMatrix();
  std::vector<rig::Bone> bones = {
      MakeBone(-1, Vec3(0, 0.1, 0), 0.5), MakeBone(0, Vec3(0.5, 0.1, 0), 0.4, turn),
      MakeBone(1, Vec3(0.8, 0.3, 0), 0.3, turn * turn), MakeBone(-1, Vec3(0, -0.2, 0.1), 0.2)};
  const char* names[] = {"hip", "thigh", "knee \"L\"", "tail"};
  for (size_t i = 0; i < bones.size(); ++i) bones[i].name = names[i];
  return rig::Skeleton::Create(std::move(bones), "leg").value();
}

KeyframeDocument MakeLegDocument() {
  KeyframeDocument document;
  document.rig_path = "../rigs/leg.json";
  document.range = {30.0, -5, 90};
  // Out of skeleton order and with an empty track: the writer sorts and drops.
  document.clip.tracks = {
      Track{2,
            {Key{0.0, Vec3(0, 0, 0), Interpolation::kCatmullRom},
             Key{0.1, Vec3(1.0 / 3.0, -360, 1e-17), Interpolation::kLinear},
             Key{2.5, Vec3(10, 20, 30), Interpolation::kStep}}},
      Track{1, {}},
      Track{0, {Key{1.0 / 3.0, Vec3(0.1, 0.2, 0.3), Interpolation::kCatmullRom}}},
  };
  document.handles = {{2, true}, {0, false}};
  return document;
}

TEST(KeyframeFile, WritesTheDocumentedLayout) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  KeyframeDocument document;
  document.rig_path = "chain.json";
  document.clip.tracks = {Track{1,
                                {Key{0, Vec3(0, 0, 0), Interpolation::kCatmullRom},
                                 Key{0.5, Vec3(10, -20, 0.1), Interpolation::kStep}}},
                          Track{0, {}}};
  document.handles = {{1, true, 4, false}, {0, false, 0, true}};
  EXPECT_EQ(
      WriteKeyframeText(document, chain),
      "{\"format\": \"marionette-keys\", \"version\": 4,\n"
      " \"rig\": {\"path\": \"chain.json\", \"fingerprint\": \"f9c2b2482bcaaf0f\"},\n"
      " \"fps\": 24, \"range\": {\"start_frame\": 0, \"end_frame\": 48},\n"
      " \"tracks\": [\n"
      "  {\"bone\": \"bone_1\", \"keys\": [\n"
      "    {\"t\": 0, \"xzx\": [0, 0, 0], \"interpolation\": \"catmull-rom\"},\n"
      "    {\"t\": 0.5, \"xzx\": [10, -20, 0.10000000000000001], \"interpolation\": "
      "\"step\"}]}],\n"
      " \"ik_handles\": [\n"
      "  {\"bone\": \"bone_1\", \"pinned\": true, \"chain\": 4, \"position_only\": false},\n"
      "  {\"bone\": \"bone_0\", \"pinned\": false, \"chain\": 0, \"position_only\": true}]}\n");
}

// Version 1 had no chain lengths and its pins held the tip only: such a file reads as chains up
// to the root and position-only pins, and saves as the current version with the same meaning.
TEST(KeyframeFile, ReadsVersionOneHandlesAsUnlimitedChainsAndPositionPins) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const std::string text =
      "{\"format\": \"marionette-keys\", \"version\": 1,\n"
      " \"rig\": {\"path\": \"chain.json\", \"fingerprint\": \"f9c2b2482bcaaf0f\"},\n"
      " \"fps\": 24, \"range\": {\"start_frame\": 0, \"end_frame\": 48},\n"
      " \"tracks\": [],\n"
      " \"ik_handles\": [\n"
      "  {\"bone\": \"bone_1\", \"pinned\": true},\n"
      "  {\"bone\": \"bone_0\", \"pinned\": false}]}\n";
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "old.keys.json", chain);
  ASSERT_TRUE(load.ok()) << load.error().message;
  const std::vector<rig::IkHandleSetup> expected = {{1, true, 0, true}, {0, false, 0, true}};
  EXPECT_EQ(load->document.handles, expected);
  const std::string saved = WriteKeyframeText(load->document, chain);
  EXPECT_NE(saved.find("\"version\": 4"), std::string::npos) << saved;
  EXPECT_NE(saved.find("{\"bone\": \"bone_1\", \"pinned\": true, \"chain\": 0, "
                       "\"position_only\": true}"),
            std::string::npos)
      << saved;
}

TEST(KeyframeFile, WritesAnEmptyDocument) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  KeyframeDocument document;
  document.rig_path = "chain.json";
  const std::string text = WriteKeyframeText(document, chain);
  EXPECT_NE(text.find(" \"tracks\": [],\n \"ik_handles\": []}\n"), std::string::npos) << text;
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "empty.keys.json", chain);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_TRUE(load->document.clip.tracks.empty());
  EXPECT_TRUE(load->document.handles.empty());
  EXPECT_EQ(WriteKeyframeText(load->document, chain), text);
}

// Hash input for MakeChain(2, 1): "bone_0\0-1\0" + identity rows + "\0", "bone_1\0" "0\0" +
// rows with x translation 1 + "\0"; the value was computed independently of this code.
TEST(KeyframeFile, FingerprintIsFnv1aOfNamesParentsAndRestTransforms) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  EXPECT_EQ(SkeletonFingerprint(chain), "f9c2b2482bcaaf0f");
  EXPECT_EQ(SkeletonFingerprint(rig::Skeleton()), "cbf29ce484222325");  // the offset basis

  const rig::Skeleton leg = MakeLeg();
  EXPECT_EQ(SkeletonFingerprint(leg), SkeletonFingerprint(MakeLeg()));
  EXPECT_EQ(SkeletonFingerprint(leg).size(), 16u);
  // The leg's values, computed independently of this code from the 17-digit text of its rest
  // transforms. The knee's turn·turn has cos² 30° − sin² 30° on its diagonal, which is
  // 0.50000000000000011 when the product is fused (FMA, as -march=native builds on x86-64 with
  // FMA do) and 0.50000000000000022 when it is rounded in two steps; the text, and so the
  // fingerprint, follows. Every other number of the leg is the same either way.
  const Mat3 knee = leg.bone(2).rest_T.linear();
  EXPECT_EQ(knee(1, 1), knee(0, 0));
  if (knee(0, 0) == 0.50000000000000011) {
    EXPECT_EQ(SkeletonFingerprint(leg), "ed157c69cb793ca1");
  } else {
    EXPECT_EQ(knee(0, 0), 0.50000000000000022);
    EXPECT_EQ(SkeletonFingerprint(leg), "a4b8d5f04e154939");
  }
  std::vector<rig::Bone> bones(leg.bones().begin(), leg.bones().end());
  const auto changed = [&](auto change) {
    std::vector<rig::Bone> copy = bones;
    change(copy);
    return SkeletonFingerprint(rig::Skeleton::Create(copy, "leg").value());
  };
  const std::string original = SkeletonFingerprint(leg);
  EXPECT_NE(changed([](std::vector<rig::Bone>& b) { b[1].name = "thigh2"; }), original);
  EXPECT_NE(changed([](std::vector<rig::Bone>& b) { b[3].parent = 0; }), original);
  EXPECT_NE(changed([](std::vector<rig::Bone>& b) {
              b[2].rest_T.translation().x() = std::nextafter(0.8, 1.0);
            }),
            original);
  // Lengths and limits are not part of the fingerprint.
  EXPECT_EQ(changed([](std::vector<rig::Bone>& b) {
              b[2].length = 7;
              b[2].xzx_max = Vec3(1, 2, 3);
            }),
            original);
}

TEST(KeyframeFile, SaveLoadSaveIsByteIdentical) {
  const rig::Skeleton leg = MakeLeg();
  const KeyframeDocument document = MakeLegDocument();
  const std::string dir = testing::MakeTempDir("keys");
  const std::string path = dir + "/walk.keys.json";
  ASSERT_TRUE(SaveKeyframeFile(path, document, leg).ok());
  const std::string first = Slurp(path);

  const Result<KeyframeLoad> load = ReadKeyframeFile(path, leg);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_TRUE(load->fingerprint_matches);
  EXPECT_TRUE(load->warnings.empty());
  const KeyframeDocument& read = load->document;
  EXPECT_EQ(read.rig_path, "../rigs/leg.json");
  EXPECT_EQ(read.range, document.range);
  EXPECT_EQ(read.clip.name, "walk");
  ASSERT_EQ(read.clip.tracks.size(), 2u);  // the empty track is not written
  EXPECT_EQ(read.clip.tracks[0], document.clip.tracks[2]);
  EXPECT_EQ(read.clip.tracks[1], document.clip.tracks[0]);  // bit-exact: 17 digits round-trip
  EXPECT_EQ(read.handles, document.handles);

  ASSERT_TRUE(SaveKeyframeFile(path, read, leg).ok());
  EXPECT_EQ(Slurp(path), first);
  EXPECT_EQ(EntryCount(dir), 1);  // no temporary file left
}

TEST(KeyframeFile, RootTranslationIsWrittenOnlyWhenPresentAndReadBackExactly) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  EXPECT_EQ(WriteKeyframeText(document, leg).find("root_translation"), std::string::npos);
  document.clip.root_translation = {{0.0, Vec3(0.1, -2, 1.0 / 3.0)}, {0.04, Vec3(0, 0, 1e-17)}};
  const std::string text = WriteKeyframeText(document, leg);
  EXPECT_NE(
      text.find(" \"root_translation\": [\n  {\"t\": 0, \"offset\": [0.10000000000000001, -2, "
                "0.33333333333333331]},\n  {\"t\": 0.040000000000000001"),
      std::string::npos)
      << text;
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_EQ(load->document.clip.root_translation, document.clip.root_translation);
  EXPECT_EQ(WriteKeyframeText(load->document, leg), text);
}

TEST(KeyframeFile, QuaternionTracksRoundTripExactly) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  Track imported{1, {}, true};
  Key linear{0.5, Vec3::Zero(), Interpolation::kLinear};
  linear.rotation = Vec4(0.1, -0.2, 1.0 / 3.0, 0.9);
  Key cubic{1.5, Vec3::Zero(), Interpolation::kCubicSpline};
  cubic.rotation = Vec4(0, 0, 0, 2);  // not unit: normalised when sampled
  cubic.in_tangent = Vec4(1, 2, 3, 4);
  cubic.out_tangent = Vec4(-1, 0, 1e-17, 0);
  imported.keys = {linear, cubic};
  document.clip.tracks.push_back(imported);
  const std::string text = WriteKeyframeText(document, leg);
  EXPECT_NE(
      text.find("{\"bone\": \"thigh\", \"rotation\": \"quaternion\", \"keys\": [\n    "
                "{\"t\": 0.5, \"q\": [0.10000000000000001, -0.20000000000000001, "
                "0.33333333333333331, 0.90000000000000002], \"interpolation\": \"linear\"},\n"
                "    {\"t\": 1.5, \"q\": [0, 0, 0, 2], \"in\": [1, 2, 3, 4], \"out\": [-1, 0, "
                "1.0000000000000001e-17, 0], \"interpolation\": \"cubic-spline\"}]}"),
      std::string::npos)
      << text;
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_TRUE(load.ok()) << load.error().message;
  ASSERT_EQ(load->document.clip.tracks.size(), 3u);
  EXPECT_EQ(load->document.clip.tracks[1], imported);
  EXPECT_EQ(WriteKeyframeText(load->document, leg), text);
}

TEST(KeyframeFile, CubicSplineKeysBelongToQuaternionTracks) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  std::string text = WriteKeyframeText(document, leg);
  text.replace(text.find("\"step\""), 6, "\"cubic-spline\"");
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.error().message,
            "walk.keys.json: tracks[1].keys[2].interpolation: unknown interpolation "
            "\"cubic-spline\" (expected \"catmull-rom\", \"linear\", \"step\" or \"bezier\")");
}

// Every handle type, stored offsets included, round trips bit for bit; default handles are not
// written at all.
TEST(KeyframeFile, BezierKeysAndHandlesRoundTripExactly) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  Track& track = document.clip.tracks[0];
  track.keys[0].interpolation = Interpolation::kBezier;
  track.keys[1].interpolation = Interpolation::kBezier;
  animation::ChannelHandles& theta1 = track.keys[1].handles[0];
  theta1 = {
      animation::HandleType::kAligned, animation::HandleType::kFree, {-0.02, 1.0 / 3.0}, {0.5, -7}};
  track.keys[1].handles[2].in_type = animation::HandleType::kVector;
  track.keys[1].handles[2].out_type = animation::HandleType::kAuto;
  const std::string text = WriteKeyframeText(document, leg);
  EXPECT_NE(text.find("{\"t\": 0, \"xzx\": [0, 0, 0], \"interpolation\": \"bezier\"},\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"interpolation\": \"bezier\", \"handles\": [{\"type\": [\"aligned\", "
                      "\"free\"], \"in\": [-0.02, 0.33333333333333331], \"out\": [0.5, -7]}, "
                      "{\"type\": [\"auto-clamped\", \"auto-clamped\"]}, {\"type\": [\"vector\", "
                      "\"auto\"]}]},\n"),
            std::string::npos)
      << text;
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_EQ(load->document.clip.tracks[1], track);
  EXPECT_EQ(WriteKeyframeText(load->document, leg), text);
}

// A version 2 file reads as it always did: members it did not have are ignored.
TEST(KeyframeFile, VersionTwoIgnoresMembersItDidNotHave) {
  const rig::Skeleton leg = MakeLeg();
  std::string text = WriteKeyframeText(MakeLegDocument(), leg);
  text.replace(text.find("\"version\": 4"), 12, "\"version\": 2");
  const std::string linear = "\"interpolation\": \"linear\"";
  text.replace(text.find(linear), linear.size(), linear + ", \"handles\": \"from the future\"");
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_EQ(load->document.clip.tracks[1], MakeLegDocument().clip.tracks[0]);
}

// Version 4: bone translation and scale tracks come back exactly, every interpolation included.
TEST(KeyframeFile, TranslationAndScaleTracksRoundTrip) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  using animation::Interpolation;
  document.clip.translations = {
      {1,
       {{0.0, Vec3(0.1, -0.2, 0.3), Interpolation::kCubicSpline, Vec3(1, 2, 3), Vec3(-1, 0.5, 0)},
        {0.5, Vec3(0, 0, 1), Interpolation::kStep},
        {1.0, Vec3(0.25, 0, 0), Interpolation::kCatmullRom}}},
      {0, {{0.0, Vec3(1, 2, 3), Interpolation::kLinear}}}};
  document.clip.scales = {{2, {{0.25, Vec3(1, 2, 0.5)}, {0.75, Vec3(1, 1, 1)}}}};
  const std::string text = WriteKeyframeText(document, leg);
  EXPECT_NE(text.find("\"translations\": [\n  {\"bone\": \"hip\""), std::string::npos) << text;
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_TRUE(load.ok()) << load.error().message;
  std::swap(document.clip.translations[0], document.clip.translations[1]);  // skeleton order
  EXPECT_EQ(load->document.clip.translations, document.clip.translations);
  EXPECT_EQ(load->document.clip.scales, document.clip.scales);
}

// Bad translation and scale tracks are one-line errors naming the place.
TEST(KeyframeFile, BadTranslationTracksNameThePlace) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  document.clip.translations = {{1, {{0.0, Vec3(0, 0, 0)}, {0.5, Vec3(1, 0, 0)}}}};
  const std::string text = WriteKeyframeText(document, leg);
  const auto error = [&](const std::string& from, const std::string& to) {
    std::string bad = text;
    bad.replace(bad.find(from), from.size(), to);
    const Result<KeyframeLoad> load = ReadKeyframeText(bad, "walk.keys.json", leg);
    return load.ok() ? std::string("loaded") : load.error().message;
  };
  EXPECT_EQ(error("{\"t\": 0.5, \"v\"", "{\"t\": 0, \"v\""),
            "walk.keys.json: translations[0].keys[1].t: key times must be strictly increasing (0 "
            "after 0)");
  EXPECT_EQ(error("\"interpolation\": \"linear\"}]", "\"interpolation\": \"bezier\"}]"),
            "walk.keys.json: translations[0].keys[1].interpolation: unknown interpolation "
            "\"bezier\" (expected \"catmull-rom\", \"linear\", \"step\" or \"cubic-spline\")");
  EXPECT_EQ(error("\"v\": [1, 0, 0]", "\"v\": [1, 0]"),
            "walk.keys.json: translations[0].keys[1].v: expected an array of 3 elements, got 2");
  EXPECT_EQ(error("\"version\": 4", "\"version\": 3"),
            "walk.keys.json: translations: bone translations and scales need version 4");
}

TEST(KeyframeFile, RootTranslationTimesMustIncrease) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  document.clip.root_translation = {{0.0, Vec3(1, 2, 3)}, {0.5, Vec3(1, 2, 3)}};
  std::string text = WriteKeyframeText(document, leg);
  const std::string second = "{\"t\": 0.5, \"offset\"";
  text.replace(text.find(second), second.size(), "{\"t\": 0, \"offset\"");
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", leg);
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.error().message,
            "walk.keys.json: root_translation[1].t: duplicate key time 0 (root_translation[0] has "
            "the same time)");
}

TEST(KeyframeFile, RobotArmClipRoundTrip) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const RigFile seed = ReadSeedRig(testing::SharedDataPath("seed-rigs/robot-arm.json")).value();
  // Computed independently from robot-arm.json with "%.17g" text and FNV-1a.
  EXPECT_EQ(SkeletonFingerprint(seed.rig.skeleton), "97af35a7b4bbb67a");
  KeyframeDocument document;
  document.rig_path = "robot-arm.json";
  document.range = {24.0, 0, 144};
  document.clip = seed.clip;
  document.handles = {{6, false}, {3, true}};
  const std::string first = WriteKeyframeText(document, seed.rig.skeleton);
  const Result<KeyframeLoad> load =
      ReadKeyframeText(first, "robot-arm.keys.json", seed.rig.skeleton);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_EQ(load->document.clip.tracks, seed.clip.tracks);
  EXPECT_EQ(load->document.clip.KeyCount(), 32);
  EXPECT_EQ(load->document.handles, document.handles);
  EXPECT_EQ(WriteKeyframeText(load->document, seed.rig.skeleton), first);
}

// The leg with "thigh" renamed "upper_leg": a different fingerprint, matched by name.
TEST(KeyframeFile, DifferentFingerprintMatchesByNameAndWarns) {
  const rig::Skeleton leg = MakeLeg();
  KeyframeDocument document = MakeLegDocument();
  document.clip.tracks[1].keys = {Key{0, Vec3(1, 2, 3), Interpolation::kLinear},
                                  Key{1, Vec3(4, 5, 6), Interpolation::kLinear}};
  document.handles.push_back({1, false});
  const std::string text = WriteKeyframeText(document, leg);

  std::vector<rig::Bone> bones(leg.bones().begin(), leg.bones().end());
  bones[1].name = "upper_leg";
  const rig::Skeleton renamed = rig::Skeleton::Create(bones, "renamed").value();
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", renamed);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_FALSE(load->fingerprint_matches);
  const std::vector<std::string> expected = {
      "walk.keys.json: rig.fingerprint: the keys were made for a different rig (fingerprint " +
          SkeletonFingerprint(leg) + ", this rig's is " + SkeletonFingerprint(renamed) +
          "); tracks and handles are matched by bone name",
      "walk.keys.json: tracks[1].bone: \"thigh\" is not in the rig; its 2 keys are left out",
      "walk.keys.json: ik_handles[2].bone: \"thigh\" is not in the rig; the handle is left out",
      "walk.keys.json: rig bones without a track: \"upper_leg\", \"tail\""};
  EXPECT_EQ(load->warnings, expected);
  ASSERT_EQ(load->document.clip.tracks.size(), 2u);
  EXPECT_EQ(load->document.clip.tracks[0].bone, 0);
  EXPECT_EQ(load->document.clip.tracks[1].bone, 2);
  EXPECT_EQ(load->document.clip.tracks[1].keys, document.clip.tracks[0].keys);
  EXPECT_EQ(load->document.handles, (std::vector<rig::IkHandleSetup>{{2, true}, {0, false}}));
}

// A rig whose bones come in another order: every name is found, only the fingerprint warns.
TEST(KeyframeFile, ReorderedRigMatchesEveryTrackByName) {
  const rig::Skeleton leg = MakeLeg();
  const KeyframeDocument document = MakeLegDocument();
  const std::string text = WriteKeyframeText(document, leg);
  std::vector<rig::Bone> bones(leg.bones().begin(), leg.bones().end());
  std::vector<rig::Bone> reordered = {bones[3], bones[0], bones[1], bones[2]};
  reordered[2].parent = 1;
  reordered[3].parent = 2;
  const rig::Skeleton other = rig::Skeleton::Create(reordered, "reordered").value();
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", other);
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_FALSE(load->fingerprint_matches);
  ASSERT_EQ(load->warnings.size(), 1u);
  EXPECT_NE(load->warnings[0].find("rig.fingerprint: the keys were made for a different rig"),
            std::string::npos);
  ASSERT_EQ(load->document.clip.tracks.size(), 2u);
  EXPECT_EQ(load->document.clip.tracks[0].bone, 1);  // hip
  EXPECT_EQ(load->document.clip.tracks[0].keys, document.clip.tracks[2].keys);
  EXPECT_EQ(load->document.clip.tracks[1].bone, 3);  // knee "L"
  EXPECT_EQ(load->document.handles, (std::vector<rig::IkHandleSetup>{{3, true}, {1, false}}));
}

TEST(KeyframeFile, RigPathIsResolvedAgainstTheFileFolder) {
  const std::string dir = testing::MakeTempDir("keys");
  fs::create_directories(dir + "/rigs");
  fs::create_directories(dir + "/anim");
  WriteTestFile(dir + "/rigs", "leg.json", "{}");
  const rig::Skeleton leg = MakeLeg();
  const KeyframeDocument document = MakeLegDocument();  // rig_path "../rigs/leg.json"
  const std::string path = dir + "/anim/walk.keys.json";
  ASSERT_TRUE(SaveKeyframeFile(path, document, leg).ok());
  const Result<std::string> rig_path = ReadKeyframeRigPath(path);
  ASSERT_TRUE(rig_path.ok()) << rig_path.error().message;
  EXPECT_EQ(*rig_path, dir + "/rigs/leg.json");

  fs::remove(dir + "/rigs/leg.json");
  const Result<std::string> missing = ReadKeyframeRigPath(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            "walk.keys.json: rig.path: rig file \"../rigs/leg.json\" not found (looked for " + dir +
                "/rigs/leg.json)");
  const Result<std::string> wrong_version = ReadKeyframeRigPath(
      WriteTestFile(dir, "v5.keys.json", R"({"format": "marionette-keys", "version": 5})"));
  ASSERT_FALSE(wrong_version.ok());
  EXPECT_EQ(wrong_version.error().message,
            "v5.keys.json: version: version 5 is not supported (supported: versions 1 to 4)");
  EXPECT_FALSE(ReadKeyframeRigPath(dir + "/absent.keys.json").ok());
}

TEST(KeyframeFile, RecognisesKeyframeFiles) {
  const std::string dir = testing::MakeTempDir("keys");
  EXPECT_TRUE(IsKeyframeFile(dir + "/not-there.keys.json"));  // by name
  EXPECT_TRUE(IsKeyframeFile(
      WriteTestFile(dir, "walk.json", R"({"format": "marionette-keys", "version": 7})")));
  EXPECT_FALSE(IsKeyframeFile(WriteTestFile(dir, "rig.json", R"({"bones": []})")));
  EXPECT_FALSE(IsKeyframeFile(WriteTestFile(dir, "eval.json", R"({"format": "marionette-eval"})")));
  EXPECT_FALSE(IsKeyframeFile(WriteTestFile(dir, "broken.json", "{")));
  EXPECT_FALSE(IsKeyframeFile(dir + "/walk.bvh"));
}

TEST(KeyframeFile, ClipIsNamedAfterTheFile) {
  const rig::Skeleton chain = testing::MakeChain(1, 1.0);
  KeyframeDocument document;
  document.rig_path = "chain.json";
  const std::string text = WriteKeyframeText(document, chain);
  EXPECT_EQ(ReadKeyframeText(text, "walk.keys.json", chain)->document.clip.name, "walk");
  EXPECT_EQ(ReadKeyframeText(text, "run.json", chain)->document.clip.name, "run");
  EXPECT_EQ(ReadKeyframeText(text, "jump", chain)->document.clip.name, "jump");
}

TEST(KeyframeFile, SaveIntoAFolderThatCannotExistKeepsTheOldFileAndSaysWhy) {
  const rig::Skeleton leg = MakeLeg();
  const std::string dir = testing::MakeTempDir("keys");
  const std::string old_path = dir + "/walk.keys.json";
  ASSERT_TRUE(SaveKeyframeFile(old_path, MakeLegDocument(), leg).ok());
  const std::string old_text = Slurp(old_path);
  // The parent "folder" is the old file itself: no one, root included, can create a file there.
  const Status status = SaveKeyframeFile(old_path + "/new.keys.json", MakeLegDocument(), leg);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message,
            "new.keys.json: cannot create a file in " + old_path + ": Not a directory");
  EXPECT_EQ(Slurp(old_path), old_text);
  EXPECT_EQ(EntryCount(dir), 1);

  const Status missing =
      SaveKeyframeFile(dir + "/no-such-folder/walk.keys.json", MakeLegDocument(), leg);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "walk.keys.json: cannot create a file in " + dir +
                                         "/no-such-folder: No such file or directory");
}

// MARIONETTE_FAIL_WRITE_AFTER_BYTES (write_file_atomic.h) makes the write stop midway as on a
// full disk.
TEST(KeyframeFile, SaveFailingMidwayKeepsTheOldFileAndLeavesNoTemporary) {
  const rig::Skeleton leg = MakeLeg();
  const std::string dir = testing::MakeTempDir("keys");
  const std::string path = dir + "/walk.keys.json";
  KeyframeDocument old_document = MakeLegDocument();
  old_document.clip.tracks.resize(1);
  ASSERT_TRUE(SaveKeyframeFile(path, old_document, leg).ok());
  const std::string old_text = Slurp(path);

  ASSERT_EQ(setenv("MARIONETTE_FAIL_WRITE_AFTER_BYTES", "100", 1), 0);
  const Status status = SaveKeyframeFile(path, MakeLegDocument(), leg);
  unsetenv("MARIONETTE_FAIL_WRITE_AFTER_BYTES");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "walk.keys.json: write failed: No space left on device");
  EXPECT_EQ(Slurp(path), old_text);
  EXPECT_EQ(EntryCount(dir), 1);
  ASSERT_TRUE(SaveKeyframeFile(path, MakeLegDocument(), leg).ok());  // without the hook
  EXPECT_EQ(Slurp(path), WriteKeyframeText(MakeLegDocument(), leg));
}

TEST(KeyframeFile, MissingFileNamesIt) {
  const Result<KeyframeLoad> load =
      ReadKeyframeFile("/nonexistent-folder/walk.keys.json", MakeLeg());
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.error().message.rfind("walk.keys.json: ", 0), 0u) << load.error().message;
}

}  // namespace
}  // namespace marionette::io
