// End to end: posing the default character by dragging its IK handles in the real window with
// real X input, as an animator does: the limb bends, the body stays, a planted foot stays, and
// holding the mouse still lets the solve finish under it. Checked through the saved keyframe file.
#include <algorithm>

#include "tests/gl/editor_e2e.h"

namespace marionette {
namespace {

// Reads a saved keyframe file's JSON.
json ReadJson(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}

// The xzx key of `bone` at time 0 in a keyframe file, or NaN when it has none.
Vec3 KeyAtZero(const json& keys, const std::string& bone) {
  for (const json& track : keys["tracks"]) {
    if (track["bone"] != bone) continue;
    for (const json& key : track["keys"]) {
      if (key["t"].get<double>() == 0) return Vec3(key["xzx"][0], key["xzx"][1], key["xzx"][2]);
    }
  }
  return Vec3::Constant(std::nan(""));
}

// The largest distance between two rest tips: the rig's size, as the solver measures it.
double RigSize(const Evaluated& rest) {
  double size = 0;
  for (const Vec3& a : rest.tips) {
    for (const Vec3& b : rest.tips) size = std::max(size, (a - b).norm());
  }
  return size;
}

class IkDragEndToEnd : public EditorEndToEnd {
 protected:
  // Drags the handle of `bone` to `fraction` of the way toward the middle of `toward` on screen
  // and holds the mouse still until the handle is within 4 px of it (10 s at most), then
  // releases, keys (I) and saves (Ctrl+S). Returns the distance in pixels at the release.
  double DragHoldKeySave(const std::string& bone, const std::string& toward, double fraction) {
    const json report = Report();
    const json handle = Handle(report, bone);
    const json goal = Named(report["bones"], "bone", toward);
    EXPECT_TRUE(handle["visible"].get<bool>()) << report.dump();
    const double x0 = handle["x"], y0 = handle["y"];
    const double x1 = x0 + fraction * (goal["x"].get<double>() - x0);
    const double y1 = y0 + fraction * (goal["y"].get<double>() - y0);
    Xdo("mousemove --sync " + Pixel(x0, y0));
    Sleep(100);
    Xdo("mousedown 1");
    Sleep(100);
    for (int s = 1; s <= 16; ++s) {
      const double t = s / 16.0;
      Xdo("mousemove " + Pixel(x0 + t * (x1 - x0), y0 + t * (y1 - y0)));
      Sleep(30);
    }
    const double x = std::lround(x1), y = std::lround(y1);
    double off = 1e9;
    WaitFor([&](const json& r) {
      const json h = Handle(r, bone);
      off = std::hypot(h["x"].get<double>() - x, h["y"].get<double>() - y);
      return off <= 4;
    });
    Xdo("mouseup 1");
    Sleep(200);
    Xdo("key i");
    Sleep(200);
    Xdo("key ctrl+s");
    EXPECT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();
    return off;
  }
};

TEST_F(IkDragEndToEnd, DraggingTheHandTowardTheChestBendsTheElbowAndLeavesTheBody) {
  const Evaluated rest = Evaluate(keys_, 0);
  const double size = RigSize(rest);
  const double off = DragHoldKeySave("hand.L", "spine.003", 0.6);
  const json saved = ReadJson(keys_);
  const Vec3 elbow = KeyAtZero(saved, "forearm.L");
  const Evaluated posed = Evaluate(keys_, 0);
  const int head = posed.Bone("head"), other = posed.Bone("hand.R");
  const double head_moved = (posed.tips[static_cast<size_t>(head)] - rest.tips[head]).norm();
  const double other_moved = (posed.tips[static_cast<size_t>(other)] - rest.tips[other]).norm();
  std::printf(
      "hand.L %.2f px from the mouse; elbow bend %.1f deg; head moved %.3g, hand.R %.3g (x rig "
      "size %.3f m)\n",
      off, elbow.y(), head_moved / size, other_moved / size, size);
  EXPECT_LE(off, 4.0);
  EXPECT_GE(elbow.y(), 25.0);
  EXPECT_LE(head_moved, 0.02 * size);
  EXPECT_LE(other_moved, 0.02 * size);
}

TEST_F(IkDragEndToEnd, DraggingAFootUpBendsTheKneeAndTheOtherFootStaysPlanted) {
  const Evaluated rest = Evaluate(keys_, 0);
  const double size = RigSize(rest);
  const double off = DragHoldKeySave("foot.L", "thigh.L", 0.5);
  const Vec3 knee = KeyAtZero(ReadJson(keys_), "shin.L");
  const Evaluated posed = Evaluate(keys_, 0);
  double other_foot = 0;
  for (const char* bone : {"foot.R", "toe.R", "shin.R"}) {
    const int b = posed.Bone(bone);
    other_foot = std::max(other_foot, (posed.tips[static_cast<size_t>(b)] - rest.tips[b]).norm());
  }
  const int head = posed.Bone("head");
  const double head_moved = (posed.tips[static_cast<size_t>(head)] - rest.tips[head]).norm();
  std::printf(
      "foot.L %.2f px from the mouse; knee bend %.1f deg; the other foot moved %.3g, the head "
      "%.3g (x rig size)\n",
      off, knee.y(), other_foot / size, head_moved / size);
  EXPECT_LE(off, 4.0);
  EXPECT_GE(knee.y(), 25.0);
  EXPECT_LE(other_foot, 1e-6 * size);
  EXPECT_LE(head_moved, 0.02 * size);
}

}  // namespace
}  // namespace marionette
