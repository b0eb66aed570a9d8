// End to end: autosave and recovery in the real window, with real X input. An animator poses the
// default character and keys it; the editor autosaves (every second here, through the state
// folder's settings.json); it is killed with SIGKILL, as in a crash; the next start offers the
// recovery in a modal; Recover brings back the edited pose exactly (compared through `marionette
// eval`), and Open Saved File and Discard leave the saved file as it was.
#include "tests/gl/editor_e2e.h"

namespace marionette {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class AutosaveEndToEnd : public EditorEndToEnd {
 protected:
  void BeforeStart() override {
    fs::create_directories(dir_ + "/state/marionette");
    std::ofstream(dir_ + "/state/marionette/settings.json")
        << R"({"autosave_interval_seconds": 1})";
    saved_ = Slurp(keys_);
  }

  // Drags hand.L's handle halfway toward the hips and keys it (I): unsaved changes.
  void EditPose() {
    const json report = Report();
    const json hand = Handle(report, "hand.L");
    const json hips = Named(report["bones"], "bone", "hips");
    const double x = hand["x"], y = hand["y"];
    Drag(x, y, x + 0.5 * (hips["x"].get<double>() - x), y + 0.5 * (hips["y"].get<double>() - y));
    Xdo("key i");
    ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == true; }));
  }

  // Waits until an autosave has been written and no other follows for 2 s (the last one holds
  // the last change); returns the recovery file's path.
  std::string WaitForLastAutosave() {
    EXPECT_TRUE(WaitFor([](const json& r) { return r["autosave"]["writes"].get<int>() >= 1; }))
        << Report().dump();
    int writes = -1;
    for (int i = 0; i < 20 && writes != Report()["autosave"]["writes"].get<int>(); ++i) {
      writes = Report()["autosave"]["writes"];
      Sleep(2000);
    }
    const json autosave = Report()["autosave"];
    EXPECT_EQ(autosave["error"], "");
    EXPECT_LT(autosave["max_stall_ms"].get<double>(), 2.0) << autosave.dump();
    std::printf("autosave: %d writes, largest stall of a frame %.3f ms\n",
                autosave["writes"].get<int>(), autosave["max_stall_ms"].get<double>());
    return autosave["path"];
  }

  // Kills the editor, starts it again, and waits for the recovery modal.
  json RestartToRecoveryModal() {
    Kill();
    EXPECT_NO_FATAL_FAILURE(Start());
    EXPECT_TRUE(WaitFor([](const json& r) {
      return r["modal"] == "recovery" && r["recovery"]["buttons"].size() == 3;
    })) << Report().dump();
    return Report();
  }

  void Click(const json& report, const std::string& button) {
    const json& at = report["recovery"]["buttons"][button];
    Xdo("mousemove --sync " + Pixel(at["x"], at["y"]));
    Sleep(100);
    Xdo("click 1");
    ASSERT_TRUE(WaitFor([](const json& r) { return r["modal"] == ""; })) << Report().dump();
  }

  std::string saved_;  // the saved file's bytes before any edit
};

TEST_F(AutosaveEndToEnd, AfterAKillRecoverRestoresTheEditedPoseExactly) {
  const std::string original = dir_ + "/original.keys.json";
  fs::copy_file(keys_, original);
  EditPose();
  const std::string recovery = WaitForLastAutosave();
  ASSERT_TRUE(fs::exists(recovery));
  // The recovery file as autosaved, in a folder of the same depth (its rig path still resolves).
  const std::string copy = dir_ + "/state/marionette/copy/autosaved.keys.json";
  fs::create_directories(fs::path(copy).parent_path());
  fs::copy_file(recovery, copy);
  EXPECT_EQ(Slurp(keys_), saved_);  // autosave never writes the document

  const json modal = RestartToRecoveryModal();
  EXPECT_EQ(modal["recovery"]["file"], recovery);
  EXPECT_EQ(modal["recovery"]["document"], keys_);
  ASSERT_NO_FATAL_FAILURE(Click(modal, "Recover"));
  const json recovered = Report();
  EXPECT_EQ(recovered["dirty"], true);
  EXPECT_EQ(recovered["file"], keys_);
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();
  EXPECT_FALSE(fs::exists(recovery));  // a clean save removes it

  const Evaluated before = Evaluate(original, 0);
  const int hand = before.Bone("hand.L");
  for (double t : {0.0, 0.5, 1.0}) {
    const Evaluated saved = Evaluate(keys_, t), autosaved = Evaluate(copy, t);
    for (size_t b = 0; b < saved.tips.size(); ++b) {
      EXPECT_EQ(saved.tips[b], autosaved.tips[b]) << saved.names[b] << " at t = " << t;
      EXPECT_TRUE(saved.transforms[b].matrix() == autosaved.transforms[b].matrix())
          << saved.names[b] << " at t = " << t;
    }
  }
  const double moved =
      (Evaluate(keys_, 0).tips[static_cast<size_t>(hand)] - before.tips[static_cast<size_t>(hand)])
          .norm();
  EXPECT_GT(moved, 0.05) << "the recovered pose is the edited one, not the saved one";
}

TEST_F(AutosaveEndToEnd, OpenSavedKeepsTheRecoveryFileAndDiscardRemovesIt) {
  EditPose();
  const std::string recovery = WaitForLastAutosave();

  ASSERT_NO_FATAL_FAILURE(Click(RestartToRecoveryModal(), "Open Saved File"));
  EXPECT_EQ(Report()["dirty"], false);
  EXPECT_EQ(Slurp(keys_), saved_);
  EXPECT_TRUE(fs::exists(recovery));  // still listed in File > Recover Last Session

  ASSERT_NO_FATAL_FAILURE(Click(RestartToRecoveryModal(), "Discard"));
  EXPECT_EQ(Report()["dirty"], false);
  EXPECT_EQ(Slurp(keys_), saved_);
  EXPECT_FALSE(fs::exists(recovery));

  Kill();
  ASSERT_NO_FATAL_FAILURE(Start());
  ASSERT_TRUE(WaitFor([](const json& r) { return r["handles"].size() == 4; }));
  EXPECT_EQ(Report()["modal"], "");  // nothing left to recover
}

}  // namespace
}  // namespace marionette
