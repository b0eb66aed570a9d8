// End to end: the graph editor in the real window, driven by real X input through xdotool. The
// app reports where the graph's keys and handles are drawn (MARIONETTE_REPORT_FILE "graph"); the
// saved keyframe file says what the drags did to the curves.
#include "tests/gl/editor_e2e.h"

namespace marionette {
namespace {

class GraphEditorEndToEnd : public EditorEndToEnd {
 protected:
  // The graph point of `bone` on `channel` at time t ("key", "in" or "out").
  static json Point(const json& report, const std::string& bone, int channel, double t,
                    const std::string& part) {
    for (const json& p : report["graph"]) {
      if (p["bone"] == bone && p["channel"] == channel && p["part"] == part &&
          std::abs(p["t"].get<double>() - t) < 1e-6) {
        return p;
      }
    }
    return json();
  }

  // Every graph point's position, in report order.
  static std::vector<double> Positions(const json& report) {
    std::vector<double> out;
    for (const json& p : report["graph"]) {
      out.push_back(p["x"]);
      out.push_back(p["y"]);
    }
    return out;
  }

  // upper_arm.L's key at time t in the keyframe file on disk.
  json SavedKey(double t) {
    std::ifstream in(keys_);
    const json file = json::parse(in);
    for (const json& track : file["tracks"]) {
      if (track["bone"] != "upper_arm.L") continue;
      for (const json& key : track["keys"]) {
        if (std::abs(key["t"].get<double>() - t) < 1e-9) return key;
      }
    }
    return json();
  }
};

// Select upper_arm.L, Ctrl+Tab to the graph editor, drag its bend key at 1 s up by 20 pixels,
// then the out-handle of its key at 1.4 s; save; undo twice and the curve is back.
TEST_F(GraphEditorEndToEnd, DragAKeyAndAHandleThenUndoBoth) {
  const std::string bone = "upper_arm.L";
  const json middle = Named(Report()["bones"], "bone", bone);
  Xdo("mousemove --sync " + Pixel(middle["x"], middle["y"]));
  Sleep(100);
  Xdo("click 1");
  ASSERT_TRUE(WaitFor([&](const json& r) { return r["active_bone"] == bone; }));
  Xdo("key ctrl+Tab");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return r["timeline"] == "graph" && !Point(r, bone, 1, 1.0, "key").is_null();
  })) << Report().dump();
  Sleep(300);  // the value range settles on the first frames
  const json before = Report();
  const double bend_before = SavedKey(1.0)["xzx"][1];

  const json key = Point(before, bone, 1, 1.0, "key");
  Drag(key["x"], key["y"], key["x"], key["y"].get<double>() - 20, 10);
  ASSERT_TRUE(WaitFor([&](const json& r) { return r["steps"] == 1; })) << Report().dump();
  const json moved = Point(Report(), bone, 1, 1.0, "key");
  EXPECT_NEAR(moved["y"].get<double>(), key["y"].get<double>() - 20, 1.0);
  EXPECT_NEAR(moved["x"].get<double>(), key["x"].get<double>(), 0.5);  // still on its frame

  const json handle = Point(Report(), bone, 1, 1.4, "out");
  ASSERT_FALSE(handle.is_null()) << Report().dump();
  Drag(handle["x"], handle["y"], handle["x"].get<double>() + 20, handle["y"].get<double>() + 30,
       10);
  ASSERT_TRUE(WaitFor([&](const json& r) { return r["steps"] == 2; })) << Report().dump();
  const json dragged = Point(Report(), bone, 1, 1.4, "out");
  EXPECT_NEAR(dragged["x"].get<double>(), handle["x"].get<double>() + 20, 1.5);
  EXPECT_NEAR(dragged["y"].get<double>(), handle["y"].get<double>() + 30, 1.5);

  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();
  EXPECT_GT(SavedKey(1.0)["xzx"][1].get<double>(), bend_before + 0.5);  // the key went up
  const json shaped = SavedKey(1.4);
  EXPECT_EQ(shaped["interpolation"], "bezier");
  EXPECT_EQ(shaped["handles"][1]["type"][1], "aligned");  // the dragged side, and its twin
  EXPECT_EQ(shaped["handles"][1]["type"][0], "aligned");
  ASSERT_EQ(std::system(("import -window root '" + dir_ + "/graph.png'").c_str()), 0);

  Xdo("key ctrl+z");
  Sleep(150);
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == true; }));
  Sleep(300);
  const std::vector<double> back = Positions(Report()), original = Positions(before);
  ASSERT_EQ(back.size(), original.size());
  for (size_t i = 0; i < back.size(); ++i) EXPECT_NEAR(back[i], original[i], 0.5) << i;
}

}  // namespace
}  // namespace marionette
