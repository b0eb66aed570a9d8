#include "app/ui/flat_fill.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace marionette::app {
namespace {

TEST(OpaqueOver, BlendsEachChannelAndRounds) {
  // (30 · 245 + 255 · 10 + 127) / 255 = 39.3 → 39; the same for 34 gives 43.2 → 43.
  EXPECT_EQ(OpaqueOver(IM_COL32(30, 30, 34, 255), IM_COL32(255, 255, 255, 10)),
            IM_COL32(39, 39, 43, 255));
  EXPECT_EQ(OpaqueOver(IM_COL32(30, 30, 34, 255), IM_COL32(255, 170, 40, 0)),
            IM_COL32(30, 30, 34, 255));
  EXPECT_EQ(OpaqueOver(IM_COL32(30, 30, 34, 255), IM_COL32(255, 170, 40, 255)),
            IM_COL32(255, 170, 40, 255));
}

// The rectangles a fill added, as (x0, x1, colour) from their vertices (4 per rectangle).
struct Piece {
  float x0, x1;
  ImU32 color;
};

class FillWithSpanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = ImGui::CreateContext();
    list_ = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
    list_->_ResetForNewFrame();
    list_->PushClipRect(ImVec2(-1000, -1000), ImVec2(1000, 1000));
  }
  void TearDown() override {
    list_.reset();
    ImGui::DestroyContext(context_);
  }
  std::vector<Piece> Pieces() const {
    std::vector<Piece> out;
    for (int v = 0; v + 3 < list_->VtxBuffer.Size; v += 4) {
      out.push_back(
          {list_->VtxBuffer[v].pos.x, list_->VtxBuffer[v + 2].pos.x, list_->VtxBuffer[v].col});
    }
    return out;
  }
  ImGuiContext* context_ = nullptr;
  std::unique_ptr<ImDrawList> list_;
};

constexpr ImU32 kOut = IM_COL32(1, 2, 3, 255), kIn = IM_COL32(4, 5, 6, 255);

TEST_F(FillWithSpanTest, ThreePiecesThatTileTheRectangle) {
  FillWithSpan(list_.get(), ImVec2(0, 0), ImVec2(100, 10), 20, 70, kOut, kIn);
  const std::vector<Piece> pieces = Pieces();
  ASSERT_EQ(pieces.size(), 3U);
  EXPECT_EQ(pieces[0].x0, 0);
  EXPECT_EQ(pieces[0].x1, 20);
  EXPECT_EQ(pieces[0].color, kOut);
  EXPECT_EQ(pieces[1].x0, 20);
  EXPECT_EQ(pieces[1].x1, 70);
  EXPECT_EQ(pieces[1].color, kIn);
  EXPECT_EQ(pieces[2].x0, 70);
  EXPECT_EQ(pieces[2].x1, 100);
  EXPECT_EQ(pieces[2].color, kOut);
}

TEST_F(FillWithSpanTest, SpanClippedToTheRectangle) {
  FillWithSpan(list_.get(), ImVec2(0, 0), ImVec2(100, 10), -50, 150, kOut, kIn);
  const std::vector<Piece> pieces = Pieces();
  ASSERT_EQ(pieces.size(), 1U);
  EXPECT_EQ(pieces[0].x0, 0);
  EXPECT_EQ(pieces[0].x1, 100);
  EXPECT_EQ(pieces[0].color, kIn);
}

TEST_F(FillWithSpanTest, EmptyOrOutsideSpanFillsOnce) {
  FillWithSpan(list_.get(), ImVec2(0, 0), ImVec2(100, 10), 120, 150, kOut, kIn);
  FillWithSpan(list_.get(), ImVec2(0, 0), ImVec2(100, 10), 60, 40, kOut, kIn);
  const std::vector<Piece> pieces = Pieces();
  ASSERT_EQ(pieces.size(), 2U);
  for (const Piece& piece : pieces) {
    EXPECT_EQ(piece.x0, 0);
    EXPECT_EQ(piece.x1, 100);
    EXPECT_EQ(piece.color, kOut);
  }
}

}  // namespace
}  // namespace marionette::app
