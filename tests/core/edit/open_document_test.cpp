#include "core/edit/open_document.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/animation/sample_track.h"
#include "core/edit/editor.h"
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
