#include "core/edit/open_document.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "core/animation/sample_track.h"
#include "core/character/default_character.h"
#include "core/edit/editor.h"
#include "core/gltf/rig_gltf_scene.h"
#include "core/io/gltf_reader.h"
#include "tests/support/test_data.h"

namespace marionette::edit {
namespace {

TEST(OpenDocument, SeedRigAnimationOpensAsAClip) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const Document& doc = *opened->document;
  EXPECT_EQ(doc.state().clip.tracks.size(), 5u);
  EXPECT_EQ(doc.state().clip.KeyCount(), 32);
  EXPECT_EQ(doc.state().range.fps, 24.0);
  EXPECT_EQ(doc.state().range.end_frame, 144);  // 6 s
  EXPECT_NEAR(doc.PoseAt(0.5)[6].z(), -360.0, 1e-12);
}

TEST(OpenDocument, IkConstraintsBecomeHandlesAndBadFilesFail) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  Result<OpenedDocument> lamp = OpenDocument(testing::SharedDataPath("seed-rigs/ikea-lamp.json"));
  ASSERT_TRUE(lamp.ok());
  ASSERT_EQ(lamp->document->state().handles.size(), 1u);
  EXPECT_EQ(lamp->document->state().handles[0].bone, 4);
  EXPECT_EQ(lamp->document->state().range.end_frame, 48);
  Result<OpenedDocument> missing = OpenDocument("/nonexistent/rig.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("rig.json"), std::string::npos);
}

}  // namespace
}  // namespace marionette::edit

namespace marionette::edit {
namespace {

TEST(SaveDocument, KeysSavedFromTheEditorReopenWithTheSameStateAndBytes) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(opened.ok());
  const std::string dir = testing::MakeTempDir("save");
  const std::string path = dir + "/arm.keys.json";
  ASSERT_TRUE(SaveDocument(*opened->document, path).ok());
  Result<OpenedDocument> again = OpenDocument(path);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->document->state().clip.tracks, opened->document->state().clip.tracks);
  EXPECT_EQ(again->document->state().range, opened->document->state().range);
  EXPECT_TRUE(again->warnings.empty());
  const std::string path2 = dir + "/again.keys.json";
  ASSERT_TRUE(SaveDocument(*again->document, path2).ok());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(path), slurp(path2));
}

// glTF and BVH documents save as keyframe files naming their file, with their quaternion tracks
// and root translation, and reopen as they were.
TEST(SaveDocument, ImportedRigsSaveAndReopenWithTheirQuaternionsAndRootMotion) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedSimple/RiggedSimple.gltf");
  for (const std::string& input :
       {testing::SharedDataPath("gltf/RiggedSimple/RiggedSimple.gltf"),
        std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh"}) {
    Result<OpenedDocument> opened = OpenDocument(input);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    const animation::Clip& clip = opened->document->state().clip;
    ASSERT_FALSE(clip.tracks.empty()) << input;
    const std::string path = testing::MakeTempDir("imported") + "/motion.keys.json";
    ASSERT_TRUE(SaveDocument(*opened->document, path).ok());
    Result<OpenedDocument> again = OpenDocument(path);
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_TRUE(again->warnings.empty()) << again->warnings.front();
    EXPECT_EQ(again->document->state().clip.tracks, clip.tracks) << input;
    EXPECT_EQ(again->document->state().clip.root_translation, clip.root_translation) << input;
    EXPECT_EQ(again->document->state().range, opened->document->state().range) << input;
  }
}

// A document of several clips: it saves which clip and skin it edits and every other clip that
// was edited, and reopens with them; the rig file's unedited clips are not written. Export
// writes every clip.
TEST(SaveDocument, AnotherClipsEditsAndTheEditedClipComeBack) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/Fox/Fox.glb");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("gltf/Fox/Fox.glb"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Editor e(std::move(opened->document));
  ASSERT_EQ(e.ClipNames(), (std::vector<std::string>{"Survey", "Walk", "Run"}));
  const int head = e.document().rig().skeleton.FindBone("b_Head_05");
  e.selection().bones = {head};
  e.SetPlayhead(0.25);
  ASSERT_TRUE(e.InsertKeys());  // a key on Survey
  ASSERT_TRUE(e.SwitchClip(1));
  e.SetPlayhead(0.5);
  e.BeginRotate(head);
  e.UpdateRotate(Vec3(10, 20, 30));
  ASSERT_TRUE(e.CommitDrag());
  ASSERT_TRUE(e.InsertKeys());  // a key on Walk, which is edited now
  const std::string dir = testing::MakeTempDir("clips");
  ASSERT_TRUE(SaveDocument(e.document(), dir + "/fox.keys.json").ok());
  std::ifstream in(dir + "/fox.keys.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"clip\": {\"index\": 1, \"name\": \"Walk\"}"), std::string::npos);
  EXPECT_NE(text.find("\"other_clips\""), std::string::npos);
  EXPECT_EQ(text.find("\"name\": \"Run\""), std::string::npos) << "Run was not edited";
  Result<OpenedDocument> again = OpenDocument(dir + "/fox.keys.json");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->document->state().clip_index, 1);
  const std::vector<animation::Clip> reopened = again->document->AllClips(),
                                     edited = e.document().AllClips();
  ASSERT_EQ(reopened.size(), edited.size());
  for (size_t c = 0; c < edited.size(); ++c) {
    EXPECT_EQ(reopened[c].name, edited[c].name) << c;
    EXPECT_EQ(reopened[c].tracks, edited[c].tracks) << c;
    EXPECT_EQ(reopened[c].translations, edited[c].translations) << c;
    EXPECT_EQ(reopened[c].scales, edited[c].scales) << c;
    EXPECT_EQ(reopened[c].root_translation, edited[c].root_translation) << c;
  }
  ASSERT_TRUE(ExportDocument(e.document(), dir + "/fox.glb").ok());
  Result<io::GltfScene> exported = io::ReadGltf(dir + "/fox.glb");
  ASSERT_TRUE(exported.ok()) << exported.error().message;
  ASSERT_EQ(exported->animations.size(), 3u);
  EXPECT_EQ(exported->animations[1].name, "Walk");
}

// export --tolerance: a seed rig, the default character's wave, a BVH and an FBX exported with
// the default tolerance (1e-5 × the rig's size) stay within it at 1,000 random times (every
// bone's head and tip, the glTF evaluation against Marionette's), with the key counts next to a
// bake at every frame.
TEST(ExportDocument, TheExportedMotionIsWithinTheToleranceAtAnyTime) {
  std::vector<std::unique_ptr<Document>> documents;
  const auto open = [&](const std::string& path) {
    Result<OpenedDocument> opened = OpenDocument(path);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    documents.push_back(std::move(opened->document));
  };
  if (testing::HasSharedData("seed-rigs/robot-arm.json")) {
    open(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  }
  Result<character::DefaultCharacter> character = character::MakeDefaultCharacter(0.04);
  ASSERT_TRUE(character.ok()) << character.error().message;
  DocumentState wave;
  wave.clip = character->clip;
  wave.range = ClipRange(wave.clip, 24);
  documents.push_back(std::make_unique<Document>(character->rig, wave, "wave.keys.json"));
  open(std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh");
  if (testing::HasSharedData("fbx/assimp/huesitos.fbx")) {
    open(testing::SharedDataPath("fbx/assimp/huesitos.fbx"));
  }
  if (HasFatalFailure()) return;
  const std::string dir = testing::MakeTempDir("tolerance");
  std::mt19937 rng(29);
  for (const std::unique_ptr<Document>& document : documents) {
    ExportReport report;
    ASSERT_TRUE(ExportDocument(*document, dir + "/x.glb", std::nullopt, &report).ok());
    Result<io::GltfScene> scene = io::ReadGltf(dir + "/x.glb");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    const animation::TimeRange& range = document->state().range;
    std::uniform_real_distribution<double> time(std::max(0, range.start_frame) / range.fps,
                                                range.end_frame / range.fps);
    std::vector<double> times;
    for (int i = 0; i < 1000; ++i) times.push_back(time(rng));
    const double worst =
        gltf::ExportedBoneError(document->rig(), document->state().clip, *scene, 0, times);
    // The same at a key every frame (--tolerance 0), for comparison.
    ExportReport frames;
    ASSERT_TRUE(ExportDocument(*document, dir + "/f.glb", 0.0, &frames).ok());
    Result<io::GltfScene> baked = io::ReadGltf(dir + "/f.glb");
    ASSERT_TRUE(baked.ok()) << baked.error().message;
    const double frame_worst =
        gltf::ExportedBoneError(document->rig(), document->state().clip, *baked, 0, times);
    std::printf(
        "%s: %d keys (a bake at every frame: %d), worst %.3g at 1000 random times, "
        "%.3g at the checks (tolerance %.3g); a key at every frame: worst %.3g "
        "(%.3g x the size)\n",
        document->rig().name.c_str(), report.keys, report.frame_keys, worst, report.worst,
        report.tolerance, frame_worst, frame_worst / document->rig().skeleton.RestSize());
    EXPECT_EQ(frames.keys, frames.frame_keys);
    // Written as float32: the file's rounding (about 1e-7 of the size) comes on top.
    EXPECT_LE(worst, report.tolerance + 2e-7 * document->rig().skeleton.RestSize())
        << document->rig().name;
    EXPECT_LE(report.worst, report.tolerance) << document->rig().name;
  }
}

TEST(SaveDocument, AFailedOpenLeavesTheOpenDocumentUntouched) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(opened.ok());
  const DocumentState before = opened->document->state();
  const std::string dir = testing::MakeTempDir("bad");
  std::ofstream(dir + "/broken.keys.json") << "{\"format\": \"marionette-keys\", \"version\": 1,";
  Result<OpenedDocument> broken = OpenDocument(dir + "/broken.keys.json");
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().message.find("broken.keys.json"), std::string::npos);
  EXPECT_EQ(opened->document->state(), before);
}

}  // namespace
}  // namespace marionette::edit
