#include "core/edit/open_recovery.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/edit/recovery_store.h"
#include "tests/support/test_data.h"

namespace marionette::edit {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(OpenRecovery, ARecoveredRigDocumentBelongsToTheRigAndKeepsItsPoseEdit) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string rig = testing::SharedDataPath("seed-rigs/robot-arm.json");
  Result<OpenedDocument> opened = OpenDocument(rig);
  ASSERT_TRUE(opened.ok());
  Editor editor(std::move(opened->document));
  editor.SetPlayhead(0.5);
  editor.BeginRotate(1);
  editor.UpdateRotate(Vec3(0, 15, 0));
  ASSERT_TRUE(editor.CommitDrag());
  const std::string folder = testing::MakeTempDir("recovered");
  const std::string path = RecoveryPath(folder, rig);
  ASSERT_TRUE(WriteRecovery(SnapshotForRecovery(editor, path)).ok());

  Result<RecoveredDocument> recovered = OpenRecovery(path);
  ASSERT_TRUE(recovered.ok()) << recovered.error().message;
  const Document& document = *recovered->opened.document;
  EXPECT_EQ(document.path(), rig);  // Save goes on to Save As beside the rig, not here
  EXPECT_EQ(std::filesystem::path(document.rig_path()).lexically_normal(), rig);
  EXPECT_EQ(document.state(), editor.document().state());
  EXPECT_EQ(recovered->playhead, 0.5);
}

TEST(OpenRecovery, AKeyframeFileWithoutARecoveryMemberOrWithABadOneIsRefused) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(opened.ok());
  Editor editor(std::move(opened->document));
  const std::string folder = testing::MakeTempDir("recovered");
  const std::string plain = folder + "/plain.keys.json";
  ASSERT_TRUE(SaveDocument(editor.document(), plain).ok());
  Result<RecoveredDocument> refused = OpenRecovery(plain);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "plain.keys.json: not a recovery file (no \"recovery\" member)");

  const std::string path = folder + "/bad.keys.json";
  ASSERT_TRUE(WriteRecovery(SnapshotForRecovery(editor, path)).ok());
  std::string text = Slurp(path);
  const size_t playhead = text.find("\"playhead\": 0");
  ASSERT_NE(playhead, std::string::npos) << text;
  text.replace(playhead, 13, "\"playhead\": \"soon\"");
  std::ofstream(path, std::ios::binary) << text;
  Result<RecoveredDocument> bad = OpenRecovery(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "bad.keys.json: recovery.playhead: not a number (got a string)");
  EXPECT_FALSE(OpenRecovery(folder + "/missing.keys.json").ok());
}

}  // namespace
}  // namespace marionette::edit
