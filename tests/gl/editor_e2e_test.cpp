// End to end: the real marionette window under X (Xvfb in CI), driven by real X input through
// xdotool. The app reports where its IK handles and timeline ruler are on screen
// (MARIONETTE_REPORT_FILE); the input itself is real mouse and keyboard events. Skips without a
// display or without xdotool.
#include "tests/gl/editor_e2e.h"

namespace marionette {
namespace {

TEST_F(EditorEndToEnd, DragAHandleKeyItSaveItThenUndo) {
  const Vec3 rest_tip = HandTip(keys_, 0);
  const json before = Report();
  const json hand = Handle(before, "hand.L");
  ASSERT_TRUE(hand["visible"].get<bool>());
  const double x0 = hand["x"], y0 = hand["y"];
  // Drag the left hand's handle 60 px right and 50 px up on screen.
  Drag(x0, y0, x0 + 60, y0 - 50);
  ASSERT_TRUE(WaitFor([&](const json& r) {
    const json h = Handle(r, "hand.L");
    return r["dirty"] == true &&
           std::hypot(h["x"].get<double>() - x0, h["y"].get<double>() - y0) > 20;
  })) << Report().dump();
  Xdo("key i");
  Sleep(200);
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();

  // The saved file holds a key at frame 0 whose pose moved the tip the way the mouse went.
  const Vec3 moved = HandTip(keys_, 0) - rest_tip;
  const json camera = Report()["camera"];
  const Vec3 right(camera["right"][0], camera["right"][1], camera["right"][2]);
  const Vec3 up(camera["up"][0], camera["up"][1], camera["up"][2]);
  std::printf("hand.L tip moved (%.3f, %.3f, %.3f) m: %.3f m right, %.3f m up on screen\n",
              moved.x(), moved.y(), moved.z(), moved.dot(right), moved.dot(up));
  EXPECT_GT(moved.dot(right), 0.03);
  EXPECT_GT(moved.dot(up), 0.03);
  EXPECT_GT(moved.dot(up) / moved.dot(right), 0.4);  // roughly the drag's 50:60 slant
  EXPECT_LT(moved.dot(up) / moved.dot(right), 2.5);

  // Ctrl+Z twice: the key, then the drag; the handle is back where it was.
  Xdo("key ctrl+z");
  Sleep(150);
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    const json h = Handle(r, "hand.L");
    return std::hypot(h["x"].get<double>() - x0, h["y"].get<double>() - y0) < 0.5;
  })) << Report().dump();
  EXPECT_EQ(Report()["dirty"], true);  // back to before the save
}

TEST_F(EditorEndToEnd, ScrubbingTheRulerChangesWhatIsDrawn) {
  const json before = Report();
  const json ruler = before["ruler"];
  const double x33 = ruler["frame0_x"].get<double>() + 34 * ruler["pixels_per_frame"].get<double>();
  const std::string shot0 = dir_ + "/frame0.png", shot34 = dir_ + "/frame34.png";
  ASSERT_EQ(std::system(("import -window root '" + shot0 + "'").c_str()), 0);
  Drag(ruler["frame0_x"].get<double>() + 2, ruler["y"].get<double>(), x33, ruler["y"], 8);
  ASSERT_TRUE(WaitFor([](const json& r) { return r["frame_number"] == 34; })) << Report().dump();
  Sleep(300);
  ASSERT_EQ(std::system(("import -window root '" + shot34 + "'").c_str()), 0);
  // The viewport (between the side panels, above the timeline) differs: the arm is raised.
  const std::string diff = Output("compare -metric AE -fuzz 5% -crop 700x500+260+40 '" + shot0 +
                                  "' '" + shot34 + "' null: 2>&1");
  const double changed = std::atof(diff.c_str());
  std::printf("scrubbing to frame 34 changed %.0f viewport pixels\n", changed);
  EXPECT_GT(changed, 2000);
}

// Left alone, the editor draws nothing (its frames would draw what is on screen); a change
// (Alt+K, the skinning method) draws again. The report is rewritten only when a member changes,
// so an unchanged frames_drawn over 2 s is the idle check.
TEST_F(EditorEndToEnd, AnIdleEditorDrawsNothingUntilSomethingChanges) {
  Sleep(1000);  // the start's settle frames
  const long before = Report()["frames_drawn"].get<long>();
  EXPECT_GT(before, 0);
  Xdo("mousemove 640 300");  // over the 3D view: nothing on screen changes
  Sleep(2000);
  const long idle = Report()["frames_drawn"].get<long>();
  std::printf("frames drawn at start %ld, after 2 s idle %ld\n", before, idle);
  EXPECT_LE(idle - before, 2);
  Xdo("key alt+k");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["skinning"] == "dqs"; })) << Report().dump();
  EXPECT_GT(Report()["frames_drawn"].get<long>(), idle);
}

// On llvmpipe the editor redraws only what changed (app/ui/partial_redraw.h). After scrubbing, an
// IK drag, a selection, menus, the graph editor, the rotate tool, the view toggles and playback,
// drawn almost all in part, the screen is the frame drawn whole: exposing the window (unmap, map)
// draws it whole, and not one pixel differs (the bottom row, which holds the partial redraws'
// stamp in its low bits, left out). So too with translucent UI over the 3D view, drawn in part:
// the rotate tool's hint and dashed line while the mouse moves, and a modal's dimming as it fades
// in.
TEST_F(EditorEndToEnd, APartialRedrawGivesThePixelsOfAWholeOne) {
  const json report = Report();
  const json& ruler = report["ruler"];
  const double frame0 = ruler["frame0_x"].get<double>(), step = ruler["pixels_per_frame"];
  const auto at = [](double x, double y) {
    Xdo("mousemove " + std::to_string(static_cast<int>(x)) + " " +
        std::to_string(static_cast<int>(y)));
  };
  // Screenshots before and after an exposure; the number of pixels that differ in the top `rows`.
  // steady: nothing draws after the exposed frame, which is then the last one, drawn whole.
  int shot = 0;
  const auto differing_after_exposure = [&](int rows, bool steady) {
    const std::string partial = dir_ + "/partial" + std::to_string(shot) + ".png";
    const std::string whole = dir_ + "/whole" + std::to_string(shot++) + ".png";
    EXPECT_EQ(std::system(("import -window root '" + partial + "'").c_str()), 0);
    const json before = Report();
    const long drawn = before["frames_drawn"];
    Xdo("windowunmap --sync " + window_);
    Sleep(300);
    Xdo("windowmap --sync " + window_);
    Xdo("windowfocus --sync " + window_);
    EXPECT_TRUE(WaitFor([&](const json& r) { return r["frames_drawn"].get<long>() > drawn; }));
    Sleep(300);
    if (steady) {  // the exposed frame was drawn whole
      EXPECT_EQ(Report()["frames_partial"], before["frames_partial"]);
    }
    EXPECT_EQ(std::system(("import -window root '" + whole + "'").c_str()), 0);
    const std::string differing = Output("compare -metric AE -crop 1280x" + std::to_string(rows) +
                                         "+0+0 '" + partial + "' '" + whole + "' null: 2>&1");
    return std::atof(differing.c_str());
  };
  at(frame0 + 10 * step, ruler["y"].get<double>());
  Xdo("click 1");
  Sleep(300);
  const json hand = Handle(report, "hand.L");
  Drag(hand["x"], hand["y"], hand["x"].get<double>() + 36, hand["y"].get<double>() - 70);
  for (const char* keys : {"alt+o", "alt+t", "Right", "Right", "alt+z", "alt+w"}) {
    Xdo(std::string("key ") + keys);
    Sleep(300);
  }
  at(90, 170);  // a bone's row in the outliner
  Xdo("click 1");
  Sleep(300);
  at(25, 10);  // File
  Xdo("click 1");
  Sleep(300);
  at(40, 60);
  Sleep(300);
  Xdo("key Escape");
  Sleep(300);
  Xdo("key ctrl+Tab");  // the graph editor and back
  Sleep(400);
  Xdo("key ctrl+Tab");
  Sleep(400);
  at(600, 300);
  Xdo("key r");  // rotate, moved, cancelled
  Sleep(200);
  at(650, 330);
  Sleep(300);
  Xdo("key Escape");
  Sleep(300);
  Xdo("key space");  // play, pause
  Sleep(800);
  Xdo("key space");
  at(640, 450);
  Sleep(600);
  const json after = Report();
  std::printf("frames drawn %ld, in part %ld\n", after["frames_drawn"].get<long>(),
              after["frames_partial"].get<long>());
  EXPECT_GT(after["frames_partial"].get<long>(), after["frames_drawn"].get<long>() / 2);
  EXPECT_EQ(differing_after_exposure(799, true), 0);
  at(600, 300);  // the rotate tool's hint and line over the view, drawn in part as it moves
  Xdo("key r");
  for (int i = 1; i <= 6; ++i) {
    Sleep(150);
    at(600 + 12 * i, 300 + 7 * i);
  }
  Sleep(400);
  // Rotating draws every frame (the status bar's frame time follows it): the status bar left out.
  EXPECT_EQ(differing_after_exposure(770, false), 0) << "rotating";
  Xdo("key Escape");
  Sleep(300);
  Xdo("key ctrl+o");  // a modal dims everything as it opens
  Sleep(1200);
  EXPECT_EQ(Report()["modal"], "unsaved-changes");  // the drag above edited the document
  EXPECT_EQ(differing_after_exposure(799, true), 0) << "a modal";
  Xdo("key Escape");
}

// View ▸ Skinning by its shortcut: with the arm raised (frame 34 of the wave) DQS draws the
// shoulder differently; Alt+K again gives back the LBS image. A view setting: not an edit.
TEST_F(EditorEndToEnd, AltKSwitchesTheSkinToDualQuaternionsAndBack) {
  const json ruler = Report()["ruler"];
  const double x34 = ruler["frame0_x"].get<double>() + 34 * ruler["pixels_per_frame"].get<double>();
  Drag(ruler["frame0_x"].get<double>() + 2, ruler["y"].get<double>(), x34, ruler["y"], 8);
  ASSERT_TRUE(WaitFor([](const json& r) { return r["frame_number"] == 34; })) << Report().dump();
  EXPECT_EQ(Report()["skinning"], "lbs");
  const std::string lbs = dir_ + "/lbs.png", dqs = dir_ + "/dqs.png", back = dir_ + "/back.png";
  const auto shoot = [](const std::string& file) {
    Sleep(300);
    return std::system(("import -window root '" + file + "'").c_str());
  };
  ASSERT_EQ(shoot(lbs), 0);
  Xdo("key alt+k");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["skinning"] == "dqs"; })) << Report().dump();
  ASSERT_EQ(shoot(dqs), 0);
  Xdo("key alt+k");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["skinning"] == "lbs"; })) << Report().dump();
  ASSERT_EQ(shoot(back), 0);
  const auto changed = [this](const std::string& a, const std::string& b) {
    return std::atof(Output("compare -metric AE -fuzz 5% -crop 700x500+260+40 '" + a + "' '" + b +
                            "' null: 2>&1")
                         .c_str());
  };
  const double to_dqs = changed(lbs, dqs), to_lbs = changed(lbs, back);
  std::printf("LBS -> DQS changed %.0f viewport pixels, back to LBS %.0f\n", to_dqs, to_lbs);
  EXPECT_GT(to_dqs, 30);
  EXPECT_LE(to_lbs, 5);
  EXPECT_EQ(Report()["dirty"], false);
}

TEST_F(EditorEndToEnd, QuittingWithUnsavedChangesAsksFirst) {
  Xdo("key i");  // a key: the document is now dirty
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == true; }));
  Xdo("key ctrl+q");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["modal"] == "unsaved-changes"; }))
      << Report().dump();
  Sleep(300);
  EXPECT_TRUE(Running());  // it asked instead of quitting
  Xdo("key Escape");       // Cancel
  ASSERT_TRUE(WaitFor([](const json& r) { return r["modal"] == ""; }));
  Sleep(200);
  EXPECT_TRUE(Running());
}

// --- rotating bones: the R key and the rotation rings ------------------------------------------

class RotateEndToEnd : public EditorEndToEnd {
 protected:
  // Clicks the middle of `bone` and waits until it is the active bone with its rings shown.
  void SelectBone(const std::string& bone) {
    const json middle = Named(Report()["bones"], "bone", bone);
    ASSERT_FALSE(middle.is_null()) << bone;
    Xdo("mousemove --sync " + Pixel(middle["x"], middle["y"]));
    Sleep(100);
    Xdo("click 1");
    ASSERT_TRUE(WaitFor([&](const json& r) {
      return r["active_bone"] == bone && r["rings"].size() == 3;
    })) << Report().dump();
  }

  // Waits for the running rotate's report to satisfy `ready`.
  bool WaitForRotate(const std::function<bool(const json&)>& ready) {
    return WaitFor([&](const json& r) { return ready(r["rotate"]); });
  }
};

TEST_F(RotateEndToEnd, RThenXXThirtyEnterTwistsTheUpperArmByThirtyDegreesAboutItsLocalX) {
  const std::string bone = "upper_arm.L";
  const Evaluated before = Evaluate(keys_, 0);
  const json report_before = Report();
  SelectBone(bone);
  Xdo("key r");
  ASSERT_TRUE(WaitForRotate([](const json& r) {
    return r["active"] == true && r["modal"] == true;
  })) << Report().dump();
  Xdo("key x");
  ASSERT_TRUE(WaitForRotate([](const json& r) { return r["axis"] == "world X"; }));
  Xdo("key x");
  ASSERT_TRUE(WaitForRotate([](const json& r) { return r["axis"] == "local X"; }));
  Xdo("type 30");
  ASSERT_TRUE(WaitForRotate([](const json& r) { return r["degrees"] == 30.0; })) << Report().dump();
  const std::string hint = Report()["rotate"]["hint"];
  std::printf("hint: %s\n", hint.c_str());
  EXPECT_EQ(hint.rfind("Rotate upper_arm.L: 30|° about local X", 0), 0U) << hint;
  EXPECT_EQ(Report()["rotate"]["at_limit"], false);
  Xdo("key Return");
  ASSERT_TRUE(
      WaitFor([](const json& r) { return r["rotate"]["active"] == false && r["dirty"] == true; }));
  Xdo("key i");
  Sleep(200);
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();

  // The saved key: θ1 + 30 exactly, and every bone from the upper arm down turned by 30° about
  // the arm's own axis (its joint to its tip, at rest here) through its joint.
  Result<edit::OpenedDocument> saved = edit::OpenDocument(keys_);
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  const rig::Skeleton& skeleton = saved->document->rig().skeleton;
  const int arm = skeleton.FindBone(bone);
  ASSERT_EQ(before.Bone(bone), arm);
  const Vec3 angles = saved->document->PoseAt(0)[static_cast<size_t>(arm)];
  EXPECT_NEAR((angles - Vec3(30, 0, 0)).norm(), 0, 1e-12) << angles.transpose();
  const Evaluated after = Evaluate(keys_, 0);
  const Affine& rest_T = skeleton.bone(arm).rest_T;
  const Vec3 joint = before.transforms[static_cast<size_t>(arm)] * rest_T.translation();
  const Vec3 axis = (before.tips[static_cast<size_t>(arm)] - joint).normalized();
  const Mat3 turn = Eigen::AngleAxisd(30 * std::numbers::pi / 180, axis).toRotationMatrix();
  // T' = T · rest_T · Rx(30°) · rest_T⁻¹ for the arm, by hand.
  Affine rx = Affine::Identity();
  rx.linear() = Eigen::AngleAxisd(30 * std::numbers::pi / 180, Vec3::UnitX()).toRotationMatrix();
  const Affine expected_arm =
      before.transforms[static_cast<size_t>(arm)] * rest_T * rx * rest_T.inverse(Eigen::Isometry);
  EXPECT_TRUE(
      after.transforms[static_cast<size_t>(arm)].matrix().isApprox(expected_arm.matrix(), 1e-6));
  double moved = 0;
  for (int b = 0; b < skeleton.size(); ++b) {
    const size_t i = static_cast<size_t>(b);
    const Vec3 expected = InSubtree(skeleton, b, arm)
                              ? Vec3(joint + turn * (before.tips[i] - joint))
                              : before.tips[i];
    EXPECT_LT((after.tips[i] - expected).norm(), 1e-6) << skeleton.bone(b).name;
    moved = std::max(moved, (after.tips[i] - before.tips[i]).norm());
  }
  std::printf("the twist moved tips below the upper arm by up to %.4f m\n", moved);
  EXPECT_GT(moved, 0.005);  // the hand and fingers hang off the arm's axis
  EXPECT_LT((after.tips[static_cast<size_t>(arm)] - before.tips[static_cast<size_t>(arm)]).norm(),
            1e-9);  // a twist leaves the arm's own tip where it was

  // Ctrl+Z twice (the key, then the rotate) gives back the exact pose; saved, it is the original.
  Xdo("key ctrl+z");
  Sleep(150);
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([&](const json& r) { return Middles(r) == Middles(report_before); }))
      << Report().dump();
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; }));
  const Evaluated restored = Evaluate(keys_, 0);
  for (size_t b = 0; b < before.tips.size(); ++b) {
    EXPECT_EQ(restored.tips[b], before.tips[b]) << before.names[b];
    EXPECT_TRUE(restored.transforms[b].matrix() == before.transforms[b].matrix());
  }
}

TEST_F(RotateEndToEnd, DraggingARingIsOneUndoStepAndEscCancelsTheRKey) {
  const json start = Report();
  SelectBone("upper_arm.L");
  const json selected = Report();
  const json ring = Named(selected["rings"], "axis", "Z");
  ASSERT_TRUE(ring["grabbable"].get<bool>()) << selected.dump();
  const double cx = selected["joint"]["x"], cy = selected["joint"]["y"];
  const double x0 = std::lround(ring["x"].get<double>()), y0 = std::lround(ring["y"].get<double>());
  // Round the joint by 40° counter-clockwise on screen, in small steps, at the grab's radius.
  const double radius = std::hypot(x0 - cx, y0 - cy), a0 = std::atan2(cy - y0, x0 - cx);
  Xdo("mousemove --sync " + Pixel(x0, y0));
  Sleep(100);
  Xdo("mousedown 1");
  Sleep(100);
  double x1 = x0, y1 = y0;
  for (int step = 1; step <= 10; ++step) {
    const double a = a0 + step * 4 * std::numbers::pi / 180;
    x1 = std::lround(cx + radius * std::cos(a));
    y1 = std::lround(cy - radius * std::sin(a));
    Xdo("mousemove " + Pixel(x1, y1));
    Sleep(40);
  }
  // The swept angle of the real (whole-pixel) mouse positions round the joint, by hand.
  const double swept = std::atan2((x0 - cx) * (cy - y1) - (cy - y0) * (x1 - cx),
                                  (x0 - cx) * (x1 - cx) + (cy - y0) * (cy - y1)) *
                       180 / std::numbers::pi;
  ASSERT_TRUE(WaitForRotate([&](const json& rot) {
    return rot["active"] == true && rot["modal"] == false && rot["axis"] == "local Z" &&
           std::abs(std::abs(rot["degrees"].get<double>()) - std::abs(swept)) < 1e-6;
  })) << Report().dump()
      << " swept " << swept;
  std::printf("ring drag: %.3f° about local Z (mouse swept %.3f°)\n",
              Report()["rotate"]["degrees"].get<double>(), swept);
  Xdo("mouseup 1");
  ASSERT_TRUE(
      WaitFor([](const json& r) { return r["rotate"]["active"] == false && r["dirty"] == true; }));
  const json arm_before = Named(selected["bones"], "bone", "forearm.L");
  const json arm_after = Named(Report()["bones"], "bone", "forearm.L");
  EXPECT_GT(std::hypot(arm_after["x"].get<double>() - arm_before["x"].get<double>(),
                       arm_after["y"].get<double>() - arm_before["y"].get<double>()),
            5.0);
  // One Ctrl+Z: the exact pose, and nothing left unsaved.
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return Middles(r) == Middles(start) && r["dirty"] == false;
  })) << Report().dump();

  // R, a turn of the mouse, then Esc: the exact pose again, and no undo step.
  Xdo("mousemove --sync " + Pixel(cx + 60, cy));
  Sleep(100);
  Xdo("key r");
  ASSERT_TRUE(WaitForRotate([](const json& rot) { return rot["active"] == true; }));
  for (int step = 1; step <= 6; ++step) {
    const double a = step * 10 * std::numbers::pi / 180;
    Xdo("mousemove " + Pixel(cx + 60 * std::cos(a), cy - 60 * std::sin(a)));
    Sleep(40);
  }
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return std::abs(r["rotate"]["degrees"].get<double>()) > 30 && Middles(r) != Middles(start);
  })) << Report().dump();
  Xdo("key Escape");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return r["rotate"]["active"] == false && Middles(r) == Middles(start);
  })) << Report().dump();
  EXPECT_EQ(Report()["dirty"], false);  // no undo step was recorded
}

}  // namespace
}  // namespace marionette
