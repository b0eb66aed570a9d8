// A key drawn as a diamond (the dope sheet's keys, the outliner's "has keys" marker).
#pragma once

#include <imgui.h>

namespace marionette::app {

inline constexpr ImU32 kKeyColor = IM_COL32(200, 200, 200, 255);
inline constexpr ImU32 kSelectedKeyColor = IM_COL32(255, 170, 40, 255);
inline constexpr ImU32 kSummaryKeyColor = IM_COL32(150, 170, 200, 255);

// A filled diamond with a dark outline: |dx| + |dy| ≤ radius around `center` (screen pixels).
void DrawKeyDiamond(ImDrawList* draw_list, const ImVec2& center, float radius, ImU32 fill);

}  // namespace marionette::app
