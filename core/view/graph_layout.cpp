#include "core/view/graph_layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <limits>

#include "core/animation/handle_edits.h"
#include "core/animation/key_handles.h"
#include "core/animation/sample_track.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::view {
namespace {

using animation::CurvePoint;
using animation::GraphPart;
using animation::Interpolation;
using animation::Key;
using animation::Track;

// The polyline's sample spacing, pixels, and the most samples it takes (a guard against absurd
// widths).
constexpr double kPolylineStepPx = 2.0;
constexpr double kMaxPolylineSteps = 1 << 16;

// A closed interval of times or values.
struct Span {
  double min = 0.0;
  double max = 0.0;
};

// The smallest interval holding `member` (time or value) of every point; points not empty.
Span RangeOf(std::span<const CurvePoint> points, double CurvePoint::*member) {
  Span span{points[0].*member, points[0].*member};
  for (const CurvePoint& p : points) {
    span = {std::min(span.min, p.*member), std::max(span.max, p.*member)};
  }
  return span;
}

// `span`, or ±half about its middle when it is narrower than kMinSpan.
Span WidenedIfFlat(Span span, double half) {
  if (span.max - span.min >= GraphLayout::kMinSpan) return span;
  const double middle = 0.5 * (span.min + span.max);
  return {middle - half, middle + half};
}

// The span that shows `inner` across `pixels` with `margin_px` (at most a quarter of `pixels`)
// left at each end.
Span WithMargin(Span inner, double pixels, double margin_px) {
  const double margin = std::clamp(margin_px, 0.0, 0.25 * pixels);
  const double per_pixel = (inner.max - inner.min) / (pixels - 2 * margin);
  return {inner.min - margin * per_pixel, inner.max + margin * per_pixel};
}

bool IsHandle(const GraphItem& item) { return item.ref.part != GraphPart::kKey; }

GraphItem MakeItem(int bone, const Key& key, int channel, GraphPart part, CurvePoint position) {
  const CurvePoint key_position{key.time, key.xzx[channel]};
  return {{bone, key.time, channel, part}, position, key_position};
}

// Appends the items of one channel of an angle track: keys, and the handles of the segments
// that have shaping handles (Bézier, and Catmull-Rom and linear ones as the Bézier handles that
// keep their curve: animation::MakeSegmentsBezier), where `bezier` holds those handles.
void AppendChannelItems(const Track& track, const Track& bezier, int channel,
                        std::vector<GraphItem>* items) {
  const std::vector<Key>& keys = track.keys;
  for (size_t k = 0; k < keys.size(); ++k) {
    const Key& key = keys[k];
    items->push_back(
        MakeItem(track.bone, key, channel, GraphPart::kKey, {key.time, key.xzx[channel]}));
    const bool in_shown = k > 0 && animation::HasShapingHandles(keys[k - 1].interpolation);
    const bool out_shown = k + 1 < keys.size() && animation::HasShapingHandles(key.interpolation);
    if (!in_shown && !out_shown) continue;
    const animation::HandlePoints handles = animation::KeyHandlePoints(bezier.keys, k, channel);
    if (in_shown) {
      items->push_back(MakeItem(track.bone, key, channel, GraphPart::kInHandle, handles.in));
    }
    if (out_shown) {
      items->push_back(MakeItem(track.bone, key, channel, GraphPart::kOutHandle, handles.out));
    }
  }
}

std::vector<ScreenPoint> ScreenPositions(std::span<const GraphItem> items,
                                         const GraphLayout& layout,
                                         std::span<const ChannelNormalisation> normalisations) {
  std::vector<ScreenPoint> points;
  points.reserve(items.size());
  for (const CurvePoint& p : ShownPositions(items, normalisations)) {
    points.push_back(layout.ToScreen(p));
  }
  return points;
}

// The times CurvePolyline samples: every kPolylineStepPx across the layout, and the keys within
// it, increasing, without repeats.
std::vector<double> PolylineTimes(const Track& track, const GraphLayout& layout) {
  const int steps = static_cast<int>(
      std::clamp(std::ceil(layout.width() / kPolylineStepPx), 1.0, kMaxPolylineSteps));
  const double t0 = layout.t_min(), span = layout.t_max() - layout.t_min();
  std::vector<double> grid(static_cast<size_t>(steps) + 1), keys;
  for (int i = 0; i <= steps; ++i) grid[static_cast<size_t>(i)] = t0 + span * i / steps;
  grid.back() = layout.t_max();
  for (const Key& key : track.keys) {
    if (key.time >= layout.t_min() && key.time <= layout.t_max()) keys.push_back(key.time);
  }
  std::vector<double> times;
  times.reserve(grid.size() + keys.size());
  std::merge(grid.begin(), grid.end(), keys.begin(), keys.end(), std::back_inserter(times));
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace

// --- GraphLayout --------------------------------------------------------------------------

GraphLayout::GraphLayout(double x0, double y0, double width, double height, double t_min,
                         double t_max, double v_min, double v_max)
    : t_min_(t_min), t_max_(t_max), v_min_(v_min), v_max_(v_max) {
  assert(t_min < t_max && v_min < v_max && "a graph needs a time and a value span");
  SetScreenArea(x0, y0, width, height);
}

GraphLayout GraphLayout::FramedOn(std::span<const CurvePoint> points, ScreenRect rect,
                                  double margin_px) {
  const CurvePoint origin{};
  if (points.empty()) points = std::span<const CurvePoint>(&origin, 1);
  const double x0 = std::min(rect.a.x, rect.b.x);
  const double y0 = std::min(rect.a.y, rect.b.y);
  const double width = std::max(std::abs(rect.a.x - rect.b.x), kMinPixels);
  const double height = std::max(std::abs(rect.a.y - rect.b.y), kMinPixels);
  const Span times = WithMargin(WidenedIfFlat(RangeOf(points, &CurvePoint::time), kFlatHalfSeconds),
                                width, margin_px);
  const Span values = WithMargin(WidenedIfFlat(RangeOf(points, &CurvePoint::value), kFlatHalfValue),
                                 height, margin_px);
  return GraphLayout(x0, y0, width, height, times.min, times.max, values.min, values.max);
}

void GraphLayout::SetScreenArea(double x0, double y0, double width, double height) {
  x0_ = x0;
  y0_ = y0;
  width_ = std::max(width, kMinPixels);
  height_ = std::max(height, kMinPixels);
}

double GraphLayout::TimeToX(double seconds) const {
  return x0_ + (seconds - t_min_) / (t_max_ - t_min_) * width_;
}

double GraphLayout::XToTime(double x) const {
  return t_min_ + (x - x0_) / width_ * (t_max_ - t_min_);
}

double GraphLayout::ValueToY(double value) const {
  return y0_ + (v_max_ - value) / (v_max_ - v_min_) * height_;
}

double GraphLayout::YToValue(double y) const {
  return v_max_ - (y - y0_) / height_ * (v_max_ - v_min_);
}

ScreenPoint GraphLayout::ToScreen(CurvePoint shown) const {
  return {TimeToX(shown.time), ValueToY(shown.value)};
}

CurvePoint GraphLayout::ToShown(ScreenPoint p) const { return {XToTime(p.x), YToValue(p.y)}; }

double GraphLayout::PixelsToSeconds(double dx) const { return dx / width_ * (t_max_ - t_min_); }

double GraphLayout::PixelsToValue(double dy) const { return -dy / height_ * (v_max_ - v_min_); }

void GraphLayout::ZoomAround(ScreenPoint p, double factor_x, double factor_y) {
  assert(factor_x > 0 && factor_y > 0 && "zoom factors must be positive");
  const CurvePoint fixed = ToShown(p);
  const double seconds = std::clamp((t_max_ - t_min_) / factor_x, kMinSpan, kMaxSpan);
  const double values = std::clamp((v_max_ - v_min_) / factor_y, kMinSpan, kMaxSpan);
  t_min_ = fixed.time - (p.x - x0_) / width_ * seconds;
  t_max_ = t_min_ + seconds;
  v_max_ = fixed.value + (p.y - y0_) / height_ * values;
  v_min_ = v_max_ - values;
}

void GraphLayout::Pan(double dx, double dy) {
  const double dt = PixelsToSeconds(dx), dv = PixelsToValue(dy);
  t_min_ += dt;
  t_max_ += dt;
  v_min_ += dv;
  v_max_ += dv;
}

// --- normalisation ------------------------------------------------------------------------

CurvePoint ChannelNormalisation::Normalise(CurvePoint p) const {
  return {p.time, Normalise(p.value)};
}

CurvePoint ChannelNormalisation::Denormalise(CurvePoint p) const {
  return {p.time, Denormalise(p.value)};
}

ChannelNormalisation NormalisationOfRange(double min, double max) {
  assert(min <= max);
  const double middle = 0.5 * (min + max);
  if (max - min < GraphLayout::kMinSpan) return {middle, 1.0};
  return {middle, 2.0 / (max - min)};
}

ChannelNormalisation CurveNormalisation(const Track& track, int channel) {
  assert(channel >= 0 && channel < 3);
  if (track.keys.empty()) return {};
  std::vector<CurvePoint> points;
  if (track.quaternion) {
    for (const Key& key : track.keys) {
      points.push_back({key.time, animation::SampleTrack(track, key.time)[channel]});
    }
  } else {
    std::vector<GraphItem> items;
    Track bezier = track;
    animation::MakeSegmentsBezier(bezier.keys);
    AppendChannelItems(track, bezier, channel, &items);
    for (const GraphItem& item : items) points.push_back(item.position);
  }
  const Span values = RangeOf(points, &CurvePoint::value);
  return NormalisationOfRange(values.min, values.max);
}

std::vector<ChannelNormalisation> ItemNormalisations(const animation::Clip& clip,
                                                     std::span<const GraphItem> items) {
  std::vector<ChannelNormalisation> normalisations;
  normalisations.reserve(items.size());
  ChannelNormalisation current;
  for (size_t i = 0; i < items.size(); ++i) {
    const animation::GraphPoint& ref = items[i].ref;
    const bool same_curve =
        i > 0 && ref.bone == items[i - 1].ref.bone && ref.channel == items[i - 1].ref.channel;
    if (!same_curve) {
      const Track* track = clip.FindTrack(ref.bone);
      current = track != nullptr ? CurveNormalisation(*track, ref.channel) : ChannelNormalisation{};
    }
    normalisations.push_back(current);
  }
  return normalisations;
}

// --- items --------------------------------------------------------------------------------

std::vector<GraphItem> GraphItems(const animation::Clip& clip, std::span<const int> bones,
                                  std::array<bool, 3> channel_visible) {
  std::vector<GraphItem> items;
  for (const int bone : bones) {
    const Track* track = clip.FindTrack(bone);
    if (track == nullptr || track->quaternion) continue;
    Track bezier = *track;
    animation::MakeSegmentsBezier(bezier.keys);
    for (int channel = 0; channel < 3; ++channel) {
      if (channel_visible[static_cast<size_t>(channel)]) {
        AppendChannelItems(*track, bezier, channel, &items);
      }
    }
  }
  return items;
}

std::vector<CurvePoint> ShownPositions(std::span<const GraphItem> items,
                                       std::span<const ChannelNormalisation> normalisations) {
  assert((normalisations.empty() || normalisations.size() == items.size()) &&
         "one normalisation per item, or none");
  std::vector<CurvePoint> shown;
  shown.reserve(items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    const CurvePoint p = items[i].position;
    shown.push_back(normalisations.empty() ? p : normalisations[i].Normalise(p));
  }
  return shown;
}

int HitTest(std::span<const GraphItem> items, const GraphLayout& layout,
            std::span<const ChannelNormalisation> normalisations, ScreenPoint p, double radius_px) {
  const std::vector<ScreenPoint> screen = ScreenPositions(items, layout, normalisations);
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < screen.size(); ++i) {
    const double distance = std::hypot(screen[i].x - p.x, screen[i].y - p.y);
    if (distance > radius_px) continue;
    const bool nearer = distance < best_distance;
    const bool handle_over_key = distance == best_distance && IsHandle(items[i]) &&
                                 !IsHandle(items[static_cast<size_t>(best)]);
    if (nearer || handle_over_key) {
      best = static_cast<int>(i);
      best_distance = distance;
    }
  }
  return best;
}

std::vector<int> ItemsInRect(std::span<const GraphItem> items, const GraphLayout& layout,
                             std::span<const ChannelNormalisation> normalisations,
                             ScreenRect rect) {
  const double x_min = std::min(rect.a.x, rect.b.x), x_max = std::max(rect.a.x, rect.b.x);
  const double y_min = std::min(rect.a.y, rect.b.y), y_max = std::max(rect.a.y, rect.b.y);
  const std::vector<ScreenPoint> screen = ScreenPositions(items, layout, normalisations);
  std::vector<int> inside;
  for (size_t i = 0; i < screen.size(); ++i) {
    const ScreenPoint c = screen[i];
    if (c.x >= x_min && c.x <= x_max && c.y >= y_min && c.y <= y_max) {
      inside.push_back(static_cast<int>(i));
    }
  }
  return inside;
}

// --- curves -------------------------------------------------------------------------------

std::vector<ScreenPoint> CurvePolyline(const Track& track, int channel, const GraphLayout& layout,
                                       const ChannelNormalisation& normalisation) {
  assert(channel >= 0 && channel < 3);
  const std::vector<Key>& keys = track.keys;
  std::vector<ScreenPoint> points;
  const auto append = [&](double t, double value) {
    points.push_back(layout.ToScreen({t, normalisation.Normalise(value)}));
  };
  size_t hint = 0, next_key = 0;
  // A quaternion track's angles each nearest the previous sample's, so the curve does not jump
  // by 360° (or to the other twist-bend-twist solution) where the principal angles would.
  Vec3 previous = Vec3::Zero();
  const auto value = [&](double t) {
    if (!track.quaternion) return animation::SampleTrack(track, t, &hint)[channel];
    previous = kinematics::RotationToEulerAngles(
        animation::SampleTrackRotation(track, t).toRotationMatrix(), previous);
    return previous[channel];
  };
  for (const double t : PolylineTimes(track, layout)) {
    while (next_key < keys.size() && keys[next_key].time < t) ++next_key;
    const bool after_step = next_key > 0 && next_key < keys.size() && keys[next_key].time == t &&
                            keys[next_key - 1].interpolation == Interpolation::kStep;
    // A step segment holds its left key's value up to the next key.
    if (after_step) append(t, value(keys[next_key - 1].time));
    append(t, value(t));
  }
  return points;
}

}  // namespace marionette::view
