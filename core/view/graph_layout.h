// GraphLayout: the graph editor's view math. Curves of one channel of a bone's angle track are
// drawn as value (degrees, or normalised units when the graph is normalised) against time
// (seconds) in a screen rectangle, pixels with x to the right and y DOWN (larger values are
// higher, so at smaller y). GUI-free: the panel feeds it pixels and draws what it says.
//
// Three spaces appear below: curve space (seconds, degrees: what the keys store), shown space
// (seconds, shown values: curve values after the curve's ChannelNormalisation, or the same
// degrees when the graph is not normalised) and screen space (pixels). GraphLayout maps shown
// space to the screen; ChannelNormalisation maps curve space to shown space.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/animation/bezier_segment.h"
#include "core/animation/graph_point.h"
#include "core/animation/track.h"
#include "core/view/timeline_layout.h"

namespace marionette::view {

// A view of shown space in a screen rectangle: times [t_min, t_max] seconds from the left edge
// to the right, values [v_min, v_max] from the bottom edge up to the top.
class GraphLayout {
 public:
  // The narrowest span ZoomAround gives (seconds or value units); FramedOn takes narrower spans
  // as flat.
  static constexpr double kMinSpan = 1e-6;
  // The widest span ZoomAround gives.
  static constexpr double kMaxSpan = 1e9;
  // What FramedOn shows around a flat span: ± this many seconds, ± this many value units.
  static constexpr double kFlatHalfSeconds = 0.5;
  static constexpr double kFlatHalfValue = 1.0;
  // The smallest width and height of the screen area, pixels.
  static constexpr double kMinPixels = 1.0;

  // The rectangle spans screen x in [x0, x0 + width] and y in [y0, y0 + height], pixels (a
  // width or height below kMinPixels, as of a collapsed panel, counts as kMinPixels);
  // t_min < t_max seconds, v_min < v_max shown units.
  GraphLayout(double x0, double y0, double width, double height, double t_min, double t_max,
              double v_min, double v_max);

  // Frames `points` (shown space) in `rect` (corners in any order): their times and values fill
  // it up to `margin_px` ≥ 0 pixels from each edge (the margin reduced to at most a quarter of
  // the width, and of the height, on each side). A span below kMinSpan (a single point, a flat
  // curve) becomes ±kFlatHalfSeconds or ±kFlatHalfValue about its middle; no points frame as
  // the single point (0, 0).
  static GraphLayout FramedOn(std::span<const animation::CurvePoint> points, ScreenRect rect,
                              double margin_px);

  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double width() const { return width_; }
  double height() const { return height_; }
  double t_min() const { return t_min_; }
  double t_max() const { return t_max_; }
  double v_min() const { return v_min_; }
  double v_max() const { return v_max_; }

  // Moves the rectangle on the screen (a resized panel), keeping the times and values shown.
  void SetScreenArea(double x0, double y0, double width, double height);

  // --- shown space <-> screen -----------------------------------------------------------
  double TimeToX(double seconds) const;
  double XToTime(double x) const;
  double ValueToY(double value) const;
  double YToValue(double y) const;
  ScreenPoint ToScreen(animation::CurvePoint shown) const;
  animation::CurvePoint ToShown(ScreenPoint p) const;
  // A horizontal distance in pixels as a duration (seconds), for drags.
  double PixelsToSeconds(double dx) const;
  // A vertical distance in pixels (positive: down) as a change of shown value (negative for a
  // drag down), for drags.
  double PixelsToValue(double dy) const;

  // --- navigation -----------------------------------------------------------------------
  // Divides the shown time span by factor_x and the value span by factor_y (> 0; > 1 zooms in;
  // each span clamped to [kMinSpan, kMaxSpan]), keeping the point under screen point p there.
  void ZoomAround(ScreenPoint p, double factor_x, double factor_y);
  // Moves the view by (dx, dy) pixels: positive dx brings later times into view, positive dy
  // smaller values (as a scroll bar would). Dragging the content along with the mouse is
  // Pan(−mouse_dx, −mouse_dy).
  void Pan(double dx, double dy);

 private:
  double x0_ = 0.0;
  double y0_ = 0.0;
  double width_ = 1.0;
  double height_ = 1.0;
  double t_min_ = 0.0;
  double t_max_ = 1.0;
  double v_min_ = 0.0;
  double v_max_ = 1.0;
};

// How one curve is shown when the graph is normalised: shown = (value − offset) · scale.
// The default is the identity (a graph that is not normalised).
struct ChannelNormalisation {
  double offset = 0.0;  // degrees
  double scale = 1.0;   // shown units per degree, > 0

  double Normalise(double value) const { return (value - offset) * scale; }
  double Denormalise(double shown) const { return shown / scale + offset; }
  // A change of shown value (a drag) as a change in degrees.
  double DenormaliseDelta(double shown_delta) const { return shown_delta / scale; }
  // The same on a point: the time is kept.
  animation::CurvePoint Normalise(animation::CurvePoint p) const;
  animation::CurvePoint Denormalise(animation::CurvePoint p) const;

  bool operator==(const ChannelNormalisation&) const = default;
};

// The normalisation taking values [min, max] (degrees, min ≤ max) to [−1, 1]; a range below
// GraphLayout::kMinSpan (flat) gets scale 1 about its middle.
ChannelNormalisation NormalisationOfRange(double min, double max);

// One drawn, pickable point of the graph: a key of one channel, or one of its Bézier handles.
struct GraphItem {
  animation::GraphPoint ref{};
  animation::CurvePoint position{};  // curve space (seconds, degrees), before normalisation
  // Its key's position, curve space (a handle's line goes there); a key's own position for a key.
  animation::CurvePoint key_position{};
};

// The items of `clip` for each bone of `bones` (in that order) that has an angle track (bones
// without a track, and quaternion tracks, have none), each channel c (0, 1, 2 = θ1, θ2, θ3)
// with channel_visible[c], in time order: every key, followed by its in-handle when the
// previous key's segment has shaping handles and its out-handle when its own segment (to a next
// key) has them (animation::HasShapingHandles: Bézier, Catmull-Rom, linear). The handles are
// those of the track with its Catmull-Rom and linear segments made Bézier
// (animation::MakeSegmentsBezier): the tangents the curve has, which a drag then takes over.
std::vector<GraphItem> GraphItems(const animation::Clip& clip, std::span<const int> bones,
                                  std::array<bool, 3> channel_visible);

// The normalisation of `track`'s channel (0, 1, 2): its range over the points GraphItems gives
// it (keys and shown handles); for a quaternion track, over its sampled angles at its keys.
// The identity for a track without keys.
ChannelNormalisation CurveNormalisation(const animation::Track& track, int channel);

// Per item, the CurveNormalisation of its curve in `clip` (the identity when the bone has no
// track).
std::vector<ChannelNormalisation> ItemNormalisations(const animation::Clip& clip,
                                                     std::span<const GraphItem> items);

// The items' positions in shown space. `normalisations`: empty (values shown as they are) or
// one per item (ItemNormalisations). The same argument below.
std::vector<animation::CurvePoint> ShownPositions(
    std::span<const GraphItem> items, std::span<const ChannelNormalisation> normalisations);

// The index of the item whose screen position is nearest to p (pixels), within radius_px
// (inclusive), or -1. At equal distance a handle is picked over a key (handles are drawn on
// top), then the earlier item.
int HitTest(std::span<const GraphItem> items, const GraphLayout& layout,
            std::span<const ChannelNormalisation> normalisations, ScreenPoint p, double radius_px);

// The indices, in order, of the items whose screen positions lie inside `rect` (corners in any
// order, edges included).
std::vector<int> ItemsInRect(std::span<const GraphItem> items, const GraphLayout& layout,
                             std::span<const ChannelNormalisation> normalisations, ScreenRect rect);

// The screen polyline of `track`'s channel (0, 1, 2) across the layout's time span: samples
// (animation::SampleTrack; a quaternion track's angles each taken nearest the previous sample's,
// so its curves stay continuous) about every 2 pixels from the
// left edge to the right edge, plus each key within the span at its exact time; a key after a
// step segment adds the step's value first at its time, so the jump is vertical. Outside the
// keys the line is flat (sampling clamps). Values shown through `normalisation`; x never
// decreases.
std::vector<ScreenPoint> CurvePolyline(const animation::Track& track, int channel,
                                       const GraphLayout& layout,
                                       const ChannelNormalisation& normalisation = {});

}  // namespace marionette::view
