#include "app/ui/draw_data_bytes.h"

#include <gtest/gtest.h>

#include <string>

namespace marionette::app {
namespace {

// One list with a triangle and its command.
struct OneList {
  ImDrawList list{nullptr};
  ImDrawList* lists[1] = {&list};
  ImDrawData data;
  OneList() {
    for (int i = 0; i < 3; ++i) list.VtxBuffer.push_back(ImDrawVert{ImVec2(i, 0), ImVec2(), 0xff});
    for (ImDrawIdx i = 0; i < 3; ++i) list.IdxBuffer.push_back(i);
    ImDrawCmd cmd;
    cmd.ElemCount = 3;
    cmd.ClipRect = ImVec4(0, 0, 100, 100);
    list.CmdBuffer.push_back(cmd);
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.DisplaySize = ImVec2(100, 100);
  }
  std::string Bytes() const {
    std::string bytes;
    AppendDrawDataBytes(data, &bytes);
    return bytes;
  }
};

// The same draw data gives the same bytes; a moved vertex, a changed colour, index, clip
// rectangle, element count or texture, or another display size, changes them.
TEST(DrawDataBytes, WhatIsDrawnChangesTheBytes) {
  const std::string base = OneList().Bytes();
  EXPECT_EQ(OneList().Bytes(), base);
  OneList moved, coloured, index, clip, count, texture, size;
  moved.list.VtxBuffer[1].pos.y = 1;
  coloured.list.VtxBuffer[2].col = 0xfe;
  index.list.IdxBuffer[2] = 1;
  clip.list.CmdBuffer[0].ClipRect.z = 50;
  count.list.CmdBuffer[0].ElemCount = 0;
  texture.list.CmdBuffer[0].TextureId = reinterpret_cast<ImTextureID>(7);
  size.data.DisplaySize.x = 99;
  for (const OneList* changed : {&moved, &coloured, &index, &clip, &count, &texture, &size}) {
    EXPECT_NE(changed->Bytes(), base);
  }
}

}  // namespace
}  // namespace marionette::app
