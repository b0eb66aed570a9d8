// A point the graph editor shows and edits: the key of one channel of a bone's track, or one of
// that key's Bézier handles.
#pragma once

namespace marionette::animation {

enum class GraphPart { kKey, kInHandle, kOutHandle };

struct GraphPoint {
  int bone = -1;
  double time = 0.0;  // the key's time, seconds (keys within kSameKeyTime are the same key)
  int channel = 0;    // 0, 1, 2 = θ1, θ2, θ3
  GraphPart part = GraphPart::kKey;

  bool operator==(const GraphPoint&) const = default;
};

}  // namespace marionette::animation
