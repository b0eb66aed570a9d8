#include "core/edit/recovery_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/edit/open_document.h"
#include "tests/support/test_data.h"

namespace marionette::edit {
namespace {

namespace fs = std::filesystem;

TEST(RecoveryStore, ARecoveryFileIsNamedAfterItsDocumentAndItsAbsolutePath) {
  const std::string a = RecoveryPath("/state/recovery", "/home/ann/walk/walk.keys.json");
  EXPECT_EQ(a.substr(0, 21), "/state/recovery/walk-");
  EXPECT_EQ(a.size(), std::string("/state/recovery/walk-").size() + 16 + 10);
  EXPECT_TRUE(a.ends_with(".keys.json"));
  EXPECT_EQ(RecoveryPath("/state/recovery", "/home/ann/walk/../walk/walk.keys.json"), a);
  EXPECT_NE(RecoveryPath("/state/recovery", "/home/bob/walk/walk.keys.json"), a);
  EXPECT_TRUE(RecoveryPath("/r", "/rigs/arm.json").starts_with("/r/arm-"));
  EXPECT_TRUE(RecoveryPath("/r", "/mocap/run.bvh").starts_with("/r/run-"));
  EXPECT_EQ(RecoveryFolder("/home/ann/.local/state/marionette"),
            "/home/ann/.local/state/marionette/recovery");
  EXPECT_EQ(RecoveryFolder(""), "");
}

// A recovery file for a saved copy of the robot arm, written through a snapshot.
class RecoveryStoreFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
    dir_ = testing::MakeTempDir("recovery");
    folder_ = dir_ + "/recovery";
    Result<OpenedDocument> rig = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
    ASSERT_TRUE(rig.ok());
    document_ = dir_ + "/arm.keys.json";
    ASSERT_TRUE(SaveDocument(*rig->document, document_).ok());
    Result<OpenedDocument> opened = OpenDocument(document_);
    ASSERT_TRUE(opened.ok());
    editor_ = std::make_unique<Editor>(std::move(opened->document));
  }

  void Write() {
    ASSERT_TRUE(
        WriteRecovery(SnapshotForRecovery(*editor_, RecoveryPath(folder_, document_))).ok());
  }

  void SetModified(const std::string& path, int seconds_from_now) {
    fs::last_write_time(path,
                        fs::file_time_type::clock::now() + std::chrono::seconds(seconds_from_now));
  }

  std::string dir_, folder_, document_;
  std::unique_ptr<Editor> editor_;
};

TEST_F(RecoveryStoreFiles, PendingOnlyWhenNewerThanTheDocumentOrTheDocumentIsGone) {
  EXPECT_FALSE(PendingRecovery(folder_, document_));
  Write();
  SetModified(document_, -60);
  const std::optional<RecoveryEntry> pending = PendingRecovery(folder_, document_);
  ASSERT_TRUE(pending);
  EXPECT_EQ(pending->path, RecoveryPath(folder_, document_));
  EXPECT_EQ(pending->document, document_);
  EXPECT_TRUE(pending->newer_than_document);
  SetModified(document_, +60);  // saved after the autosave
  EXPECT_FALSE(PendingRecovery(folder_, document_));
  fs::remove(document_);
  EXPECT_TRUE(PendingRecovery(folder_, document_));
  EXPECT_FALSE(PendingRecovery("", document_));
}

TEST_F(RecoveryStoreFiles, ListingIsNewestFirstAndSkipsWhatIsNotARecoveryFile) {
  Write();
  SetModified(RecoveryPath(folder_, document_), -120);
  const std::string other = dir_ + "/other.keys.json";
  ASSERT_TRUE(SaveDocument(editor_->document(), other).ok());
  ASSERT_TRUE(WriteRecovery(SnapshotForRecovery(*editor_, RecoveryPath(folder_, other))).ok());
  std::ofstream(folder_ + "/junk.keys.json") << "{not json";
  std::ofstream(folder_ + "/notes.txt") << "hello";
  ASSERT_TRUE(SaveDocument(editor_->document(), folder_ + "/plain.keys.json").ok());
  const std::vector<RecoveryEntry> entries = ListRecoveries(folder_);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].path, RecoveryPath(folder_, other));  // written last
  EXPECT_EQ(entries[1].document, document_);
  EXPECT_TRUE(ListRecoveries(dir_ + "/none").empty());
  RemoveRecovery(folder_, other);
  EXPECT_EQ(ListRecoveries(folder_).size(), 1u);
  EXPECT_TRUE(fs::exists(folder_ + "/junk.keys.json"));  // left alone
}

TEST_F(RecoveryStoreFiles, TheSnapshotNamesTheRigRelativeToTheRecoveryFolder) {
  const RecoverySnapshot snapshot = SnapshotForRecovery(*editor_, RecoveryPath(folder_, document_));
  EXPECT_EQ(
      snapshot.keys.rig_path,
      fs::absolute(editor_->document().rig_path()).lexically_relative(folder_).generic_string());
  ASSERT_TRUE(snapshot.keys.recovery);
  EXPECT_EQ(snapshot.keys.recovery->document, document_);
  EXPECT_TRUE(snapshot.keys.recovery->pose.empty());  // no unkeyed pose edit
  EXPECT_EQ(snapshot.keys.clip.tracks, editor_->document().state().clip.tracks);
}

}  // namespace
}  // namespace marionette::edit
