#include "app/ui/ui_damage.h"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

// A quad (two triangles) over [x0, x1) × [y0, y1), clipped to the whole 1280 × 800 screen.
void AddQuad(float x0, float y0, float x1, float y1, ImU32 color, DrawnList* list) {
  const ImVec2 corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  const int triangles[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& t : triangles) {
    DrawnTriangle triangle;
    triangle.clip = ImVec4(0, 0, 1280, 800);
    for (int k = 0; k < 3; ++k) triangle.v[k] = ImDrawVert{corners[t[k]], ImVec2(0, 0), color};
    list->triangles.push_back(triangle);
  }
}

DrawnUi OneList(const std::string& owner, std::initializer_list<ImVec4> quads,
                ImU32 color = 0xffffffff) {
  DrawnList list;
  list.owner = owner;
  for (const ImVec4& q : quads) AddQuad(q.x, q.y, q.z, q.w, color, &list);
  return {list};
}

void ExpectRect(const DamageRect& r, float x0, float y0, float x1, float y1) {
  EXPECT_EQ(r.x0, x0);
  EXPECT_EQ(r.y0, y0);
  EXPECT_EQ(r.x1, x1);
  EXPECT_EQ(r.y1, y1);
}

TEST(UiDamage, TheSameDrawDataDamagesNothing) {
  const DrawnUi ui = OneList("Timeline", {ImVec4(10, 10, 50, 30), ImVec4(100, 10, 140, 30)});
  const auto damage = UiDamage(ui, ui);
  ASSERT_TRUE(damage.has_value());
  EXPECT_TRUE(damage->empty());
}

// A playhead 2 px wide moving from x = 300 to x = 340 among unchanged quads: the old and the new
// place, and nothing else. They are 38 px apart, so two rectangles.
TEST(UiDamage, AMovedQuadDamagesItsOldAndNewPlaceOnly) {
  const DrawnUi before =
      OneList("Timeline", {ImVec4(0, 0, 200, 20), ImVec4(300, 40, 302, 200), ImVec4(0, 300, 9, 9)});
  const DrawnUi after =
      OneList("Timeline", {ImVec4(0, 0, 200, 20), ImVec4(340, 40, 342, 200), ImVec4(0, 300, 9, 9)});
  const auto damage = UiDamage(before, after);
  ASSERT_TRUE(damage.has_value());
  ASSERT_EQ(damage->size(), 2u);
  ExpectRect((*damage)[0], 300, 40, 302, 200);
  ExpectRect((*damage)[1], 340, 40, 342, 200);
}

// Fractional vertices damage the whole pixels they touch; a clip rectangle cuts the damage.
TEST(UiDamage, DamageCoversWholePixelsWithinTheClipRectangle) {
  DrawnUi before = OneList("Panel", {ImVec4(10.25F, 20.5F, 30.75F, 40.5F)});
  DrawnUi after = OneList("Panel", {ImVec4(10.25F, 20.5F, 30.75F, 40.5F)}, 0xff0000ff);
  for (DrawnTriangle& t : after[0].triangles) t.clip = ImVec4(0, 0, 1280, 30);
  const auto damage = UiDamage(before, after);
  ASSERT_TRUE(damage.has_value());
  ASSERT_EQ(damage->size(), 1u);
  ExpectRect((*damage)[0], 10, 20, 31, 41);  // the old triangles were not clipped at y = 30
  before[0].triangles.clear();
  AddQuad(10.25F, 20.5F, 30.75F, 40.5F, 0xff0000ff, &before[0]);
  for (DrawnTriangle& t : before[0].triangles) t.clip = ImVec4(0, 0, 1280, 30);
  after[0].triangles[0].v[0].col = 0xff00ff00;
  after[0].triangles[1].v[0].col = 0xff00ff00;
  const auto clipped = UiDamage(before, after);
  ASSERT_TRUE(clipped.has_value());
  ASSERT_EQ(clipped->size(), 1u);
  ExpectRect((*clipped)[0], 10, 20, 31, 30);
}

// Text that grew by a glyph: the lists' common start and end stay, what lies between is damaged
// in both frames.
TEST(UiDamage, ACountChangeDamagesWhatLiesBetweenTheCommonStartAndEnd) {
  const DrawnUi before = OneList(
      "Properties", {ImVec4(0, 0, 100, 10), ImVec4(20, 50, 28, 60), ImVec4(0, 700, 100, 710)});
  const DrawnUi after = OneList("Properties", {ImVec4(0, 0, 100, 10), ImVec4(20, 50, 28, 60),
                                               ImVec4(28, 50, 36, 60), ImVec4(0, 700, 100, 710)});
  const auto damage = UiDamage(before, after);
  ASSERT_TRUE(damage.has_value());
  ASSERT_EQ(damage->size(), 1u);
  ExpectRect((*damage)[0], 28, 50, 36, 60);
}

// A window that opened (another list), a list of another window at the same place, or a user
// callback: the whole screen.
TEST(UiDamage, AnotherSetOfWindowsIsTheWholeScreen) {
  const DrawnUi one = OneList("Outliner", {ImVec4(0, 0, 10, 10)});
  DrawnUi two = one;
  two.push_back(OneList("Tooltip", {ImVec4(5, 5, 50, 20)})[0]);
  EXPECT_FALSE(UiDamage(one, two).has_value());
  EXPECT_FALSE(UiDamage(two, one).has_value());
  EXPECT_FALSE(UiDamage(one, OneList("Properties", {ImVec4(0, 0, 10, 10)})).has_value());
  DrawnUi callback = one;
  callback[0].has_callback = true;
  EXPECT_FALSE(UiDamage(one, callback).has_value());
}

// The damage of `quads` (x0, y0, x1, y1) recoloured, in one list, with at most max_rects
// rectangles: no more than that, and every quad inside one of them.
void ExpectRecolouredQuadsCovered(const std::vector<ImVec4>& quads, int max_rects) {
  DrawnList a, b;
  a.owner = b.owner = "Sheet";
  for (const ImVec4& q : quads) {
    AddQuad(q.x, q.y, q.z, q.w, 0xffffffff, &a);
    AddQuad(q.x, q.y, q.z, q.w, 0xff000000, &b);
  }
  const auto damage = UiDamage({a}, {b}, max_rects);
  ASSERT_TRUE(damage.has_value());
  EXPECT_LE(damage->size(), static_cast<size_t>(max_rects));
  for (const ImVec4& q : quads) {
    bool covered = false;
    for (const DamageRect& r : *damage) {
      covered |= r.x0 <= q.x && r.y0 <= q.y && q.z <= r.x1 && q.w <= r.y1;
    }
    ASSERT_TRUE(covered) << q.x << " " << q.y;
  }
}

// Many scattered changes become at most max_rects rectangles that still cover every one.
TEST(UiDamage, ScatteredChangesMergeIntoAtMostMaxRectsCoveringThemAll) {
  std::vector<ImVec4> quads;
  for (int i = 0; i < 20; ++i) {
    quads.push_back(ImVec4(60.0F * i, 37.0F * i, 60.0F * i + 4, 37.0F * i + 4));
  }
  ExpectRecolouredQuadsCovered(quads, 4);
}

// Changes scattered over the whole screen, far more than are kept apart while adding (2,000 here):
// still at most max_rects rectangles, still covering every change.
TEST(UiDamage, ThousandsOfScatteredChangesStayCoveredByAFewRectangles) {
  std::vector<ImVec4> quads;
  for (int i = 0; i < 2000; ++i) {
    const float x = static_cast<float>((i * 37) % 1270), y = static_cast<float>((i * 53) % 790);
    quads.push_back(ImVec4(x, y, x + 2, y + 2));
  }
  ExpectRecolouredQuadsCovered(quads, 8);
}

}  // namespace
}  // namespace marionette::app
