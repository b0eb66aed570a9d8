// DopeSheet: the rows and key diamonds the timeline panel draws for a clip, and which keys a
// picked diamond stands for. Row 0 is the summary (every key time of the clip); then one row
// per keyed bone, in bone order. Times are seconds.
#pragma once

#include <span>
#include <vector>

#include "core/animation/track.h"
#include "core/edit/keyframe_edits.h"
#include "core/view/timeline_layout.h"

namespace marionette::view {

// The bone of the summary row in DopeSheet::row_bones.
inline constexpr int kSummaryRowBone = -1;

struct DopeSheet {
  std::vector<int> row_bones;  // per row: its bone, kSummaryRowBone for row 0
  std::vector<DopeKey> keys;   // every diamond, row by row, in time order within a row
};

// Summary times closer than animation::kSameKeyTime are one diamond.
DopeSheet BuildDopeSheet(const animation::Clip& clip);

// The keys the diamonds `indices` (into sheet.keys) stand for: a bone row's diamond is its key,
// a summary diamond every key at its time. Sorted by bone, then time, without repeats.
std::vector<edit::KeyRef> KeysOfDiamonds(const DopeSheet& sheet, std::span<const int> indices);

// Per diamond of sheet.keys: a bone row's diamond is selected when its key is in `selection`,
// a summary diamond when every key at its time is.
std::vector<bool> SelectedDiamonds(const DopeSheet& sheet, std::span<const edit::KeyRef> selection);

}  // namespace marionette::view
