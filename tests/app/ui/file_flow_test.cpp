// FileFlow headless: a host that records what the flow asks of it.
#include "app/ui/file_flow.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace marionette::app {
namespace {

class FakeHost : public FileFlowHost {
 public:
  bool dirty = false;
  std::string path = "/work/walk.keys.json";
  bool fail_saves = false;
  std::vector<std::string> calls;  // in order: "open X", "save X", "export X", "choose ...", "quit"

  bool Dirty() const override { return dirty; }
  std::string DocumentPath() const override { return path; }
  FileOutcome Open(const std::string& file) override {
    calls.push_back("open " + file);
    return {};
  }
  FileOutcome SaveTo(const std::string& file) override {
    calls.push_back("save " + file);
    if (fail_saves) return {false, file + ": write failed: No space left on device"};
    dirty = false;
    path = file;
    return {};
  }
  FileOutcome ExportTo(const std::string& file) override {
    calls.push_back("export " + file);
    return {};
  }
  void ChoosePath(PathPurpose purpose, const std::string& folder,
                  const std::string& name) override {
    const char* what = purpose == PathPurpose::kOpen     ? "open"
                       : purpose == PathPurpose::kSaveAs ? "save-as"
                                                         : "export";
    calls.push_back(std::string("choose ") + what + " in " + folder + " as " + name);
  }
  void Quit() override { calls.push_back("quit"); }
};

using Calls = std::vector<std::string>;

TEST(FileFlow, QuitWithoutChangesQuitsAtOnce) {
  FakeHost host;
  FileFlow flow(&host);
  flow.RequestQuit();
  EXPECT_EQ(host.calls, Calls{"quit"});
  EXPECT_FALSE(flow.asking_unsaved());
}

TEST(FileFlow, QuitWithChangesAsksAndCancelKeepsEverything) {
  FakeHost host;
  host.dirty = true;
  FileFlow flow(&host);
  flow.RequestQuit();
  EXPECT_TRUE(flow.asking_unsaved());
  EXPECT_STREQ(flow.pending_action(), "quitting");
  EXPECT_TRUE(host.calls.empty());
  flow.AnswerUnsaved(UnsavedAnswer::kCancel);
  EXPECT_FALSE(flow.asking_unsaved());
  EXPECT_TRUE(host.calls.empty());
}

TEST(FileFlow, SaveInThePromptSavesThenQuits) {
  FakeHost host;
  host.dirty = true;
  FileFlow flow(&host);
  flow.RequestQuit();
  flow.AnswerUnsaved(UnsavedAnswer::kSave);
  EXPECT_EQ(host.calls, (Calls{"save /work/walk.keys.json", "quit"}));
}

TEST(FileFlow, AFailedSaveInThePromptStaysAndSaysWhy) {
  FakeHost host;
  host.dirty = true;
  host.fail_saves = true;
  FileFlow flow(&host);
  flow.RequestQuit();
  flow.AnswerUnsaved(UnsavedAnswer::kSave);
  EXPECT_EQ(host.calls, Calls{"save /work/walk.keys.json"});  // and no quit
  EXPECT_EQ(flow.message(), "/work/walk.keys.json: write failed: No space left on device");
  flow.DismissMessage();
  EXPECT_EQ(flow.message(), "");
}

// A document opened from a rig has no keyframe file yet: Save goes through Save As, and the
// open that asked for it goes on once the file is saved.
TEST(FileFlow, SavingARigDocumentChoosesAPathFirstThenGoesOn) {
  FakeHost host;
  host.dirty = true;
  host.path = "/rigs/arm.json";
  FileFlow flow(&host);
  flow.RequestOpen("/rigs/lamp.json");
  EXPECT_STREQ(flow.pending_action(), "opening another file");
  flow.AnswerUnsaved(UnsavedAnswer::kSave);
  EXPECT_EQ(host.calls, Calls{"choose save-as in /rigs as arm.keys.json"});
  ASSERT_EQ(flow.choosing(), PathPurpose::kSaveAs);
  flow.PathChosen("/rigs/arm.keys.json");
  EXPECT_EQ(host.calls, (Calls{"choose save-as in /rigs as arm.keys.json",
                               "save /rigs/arm.keys.json", "open /rigs/lamp.json"}));
  EXPECT_FALSE(flow.choosing().has_value());
}

TEST(FileFlow, CancellingSaveAsCancelsWhatItWasFor) {
  FakeHost host;
  host.dirty = true;
  host.path = "/rigs/arm.json";
  FileFlow flow(&host);
  flow.RequestQuit();
  flow.AnswerUnsaved(UnsavedAnswer::kSave);
  flow.PathCancelled();
  EXPECT_EQ(host.calls, Calls{"choose save-as in /rigs as arm.keys.json"});  // no quit
  flow.RequestSaveAs();
  flow.PathChosen("/rigs/arm.keys.json");
  EXPECT_EQ(host.calls.back(), "save /rigs/arm.keys.json");  // a later Save As quits nothing
}

TEST(FileFlow, DontSaveDiscardsAndOpensTheChosenFile) {
  FakeHost host;
  host.dirty = true;
  FileFlow flow(&host);
  flow.RequestOpen("");
  flow.AnswerUnsaved(UnsavedAnswer::kDiscard);
  EXPECT_EQ(host.calls, Calls{"choose open in /work as "});
  flow.PathChosen("/work/run.keys.json");
  EXPECT_EQ(host.calls.back(), "open /work/run.keys.json");
}

TEST(FileFlow, ExportSuggestsAGlbAndAddsTheExtension) {
  FakeHost host;
  FileFlow flow(&host);
  flow.RequestExport();
  EXPECT_EQ(host.calls, Calls{"choose export in /work as walk.glb"});
  flow.PathChosen("/out/walk");
  EXPECT_EQ(host.calls.back(), "export /out/walk.glb");
  flow.RequestExport();
  flow.PathChosen("/out/walk.gltf");
  EXPECT_EQ(host.calls.back(), "export /out/walk.gltf");
}

TEST(FileFlow, SaveWritesTheKeyframeFileItCameFrom) {
  FakeHost host;
  host.dirty = true;
  FileFlow flow(&host);
  flow.RequestSave();
  EXPECT_EQ(host.calls, Calls{"save /work/walk.keys.json"});
  EXPECT_FALSE(host.dirty);
}

}  // namespace
}  // namespace marionette::app
