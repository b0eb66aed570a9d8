#include "core/edit/autosave.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/edit/open_document.h"
#include "core/edit/open_recovery.h"
#include "core/edit/recovery_store.h"
#include "tests/support/test_data.h"

namespace marionette::edit {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The robot arm saved as a keyframe file in a fresh folder, open in an editor.
class AutosaveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
    dir_ = testing::MakeTempDir("autosave");
    folder_ = dir_ + "/state/recovery";
    Result<OpenedDocument> rig = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
    ASSERT_TRUE(rig.ok());
    document_ = dir_ + "/arm.keys.json";
    ASSERT_TRUE(SaveDocument(*rig->document, document_).ok());
    Result<OpenedDocument> opened = OpenDocument(document_);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    editor_ = std::make_unique<Editor>(std::move(opened->document));
  }

  // An unkeyed pose edit at 1.25 s: bone 2 turned by 10 degrees of twist.
  void EditPose() {
    editor_->SetPlayhead(1.25);
    editor_->BeginRotate(2);
    editor_->UpdateRotate(editor_->CurrentPose()[2] + Vec3(10, 0, 0));
    ASSERT_TRUE(editor_->CommitDrag());
  }

  std::string Recovery() const { return RecoveryPath(folder_, document_); }

  std::string dir_, folder_, document_;
  std::unique_ptr<Editor> editor_;
};

TEST_F(AutosaveTest, WritesAfterTheIntervalOnlyWhileThereAreNewUnsavedChanges) {
  Autosave autosave(folder_, 30);
  EXPECT_FALSE(autosave.Tick(*editor_, 100.0));  // clean; the interval starts here
  EditPose();
  EXPECT_FALSE(autosave.Tick(*editor_, 129.9));  // dirty, but 29.9 s since the start
  EXPECT_FALSE(fs::exists(Recovery()));
  EXPECT_TRUE(autosave.Tick(*editor_, 130.0));
  autosave.Wait();
  EXPECT_TRUE(fs::exists(Recovery()));
  EXPECT_EQ(autosave.stats().writes, 1);
  EXPECT_EQ(autosave.stats().last_path, Recovery());
  EXPECT_EQ(autosave.stats().last_error, "");
  EXPECT_FALSE(autosave.Tick(*editor_, 500.0));  // nothing changed since
  ASSERT_TRUE(editor_->InsertKeys());
  EXPECT_TRUE(autosave.Tick(*editor_, 500.0));
  autosave.Wait();
  EXPECT_EQ(autosave.stats().writes, 2);
  EXPECT_FALSE(autosave.Tick(*editor_, 529.0));  // changed, but not 30 s yet
}

TEST_F(AutosaveTest, TheRecoveryFileReopensTheExactStateAndNeverTouchesTheDocument) {
  const std::string saved = Slurp(document_);
  Autosave autosave(folder_, 1);
  autosave.Tick(*editor_, 0.0);
  EditPose();
  ASSERT_TRUE(autosave.Tick(*editor_, 1.0));
  autosave.Wait();
  EXPECT_EQ(Slurp(document_), saved);

  Result<RecoveredDocument> recovered = OpenRecovery(Recovery());
  ASSERT_TRUE(recovered.ok()) << recovered.error().message;
  const Document& document = *recovered->opened.document;
  EXPECT_EQ(document.path(), fs::absolute(document_).lexically_normal().string());
  EXPECT_EQ(document.state(), editor_->document().state());  // keys, range, handles, pose edit
  ASSERT_EQ(document.state().pose_override.size(), 7u);
  Result<OpenedDocument> saved_document = OpenDocument(document_);
  ASSERT_TRUE(saved_document.ok());
  EXPECT_NE(document.state().pose_override[2], saved_document->document->PoseAt(1.25)[2]);
  EXPECT_EQ(recovered->playhead, 1.25);
  Editor again(std::move(recovered->opened.document));
  again.MarkRecovered(recovered->playhead);
  EXPECT_TRUE(again.dirty());
  EXPECT_EQ(again.timeline().playhead(), 1.25);
  EXPECT_EQ(again.CurrentPose(), editor_->CurrentPose());
}

TEST_F(AutosaveTest, ADocumentCleanAgainHasNoRecoveryFile) {
  Autosave autosave(folder_, 1);
  autosave.Tick(*editor_, 0.0);
  EditPose();
  ASSERT_TRUE(autosave.Tick(*editor_, 1.0));
  autosave.Wait();
  ASSERT_TRUE(fs::exists(Recovery()));
  ASSERT_TRUE(editor_->Undo());
  ASSERT_FALSE(editor_->dirty());
  EXPECT_FALSE(autosave.Tick(*editor_, 2.0));
  EXPECT_FALSE(fs::exists(Recovery()));
}

TEST_F(AutosaveTest, ForgetRemovesTheRecoveryFile) {
  Autosave autosave(folder_, 1);
  autosave.Tick(*editor_, 0.0);
  EditPose();
  ASSERT_TRUE(autosave.Tick(*editor_, 1.0));
  autosave.Forget(document_);  // waits for the write first
  EXPECT_FALSE(fs::exists(Recovery()));
  EXPECT_EQ(autosave.stats().writes, 1);
}

TEST_F(AutosaveTest, OffWithoutAFolderOrWithAZeroInterval) {
  EditPose();
  Autosave no_folder("", 1), zero(folder_, 0);
  EXPECT_FALSE(no_folder.enabled());
  EXPECT_FALSE(zero.enabled());
  for (double t : {0.0, 10.0, 100.0}) {
    EXPECT_FALSE(no_folder.Tick(*editor_, t));
    EXPECT_FALSE(zero.Tick(*editor_, t));
  }
  EXPECT_FALSE(fs::exists(folder_));
}

TEST_F(AutosaveTest, AWriteThatFailsIsReportedAndLeavesNoFile) {
  fs::create_directories(dir_ + "/state");
  std::ofstream(folder_) << "a file where the folder should be";
  Autosave autosave(folder_, 1);
  autosave.Tick(*editor_, 0.0);
  EditPose();
  ASSERT_TRUE(autosave.Tick(*editor_, 1.0));
  autosave.Wait();
  EXPECT_EQ(autosave.stats().writes, 1);
  EXPECT_NE(autosave.stats().last_error.find("cannot create a file in"), std::string::npos)
      << autosave.stats().last_error;
}

}  // namespace
}  // namespace marionette::edit
