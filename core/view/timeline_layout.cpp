#include "core/view/timeline_layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace marionette::view {
namespace {

// The largest tick step returned, frames (about a day at 24 fps, beyond any zoom limit).
constexpr int kMaxTickStep = 2000000;

double ClampZoom(double pixels_per_frame) {
  return std::clamp(pixels_per_frame, TimelineLayout::kMinPixelsPerFrame,
                    TimelineLayout::kMaxPixelsPerFrame);
}

}  // namespace

TimelineLayout::TimelineLayout(double fps, double x0, double width, double left_frame,
                               double pixels_per_frame)
    : fps_(fps),
      x0_(x0),
      width_(width),
      left_frame_(left_frame),
      pixels_per_frame_(ClampZoom(pixels_per_frame)) {
  assert(fps > 0 && "frames per second must be positive");
}

double TimelineLayout::FrameToX(double frame) const {
  return x0_ + (frame - left_frame_) * pixels_per_frame_;
}

double TimelineLayout::XToFrame(double x) const {
  return left_frame_ + (x - x0_) / pixels_per_frame_;
}

int TimelineLayout::XToNearestFrame(double x) const {
  return static_cast<int>(std::floor(XToFrame(x) + 0.5));
}

double TimelineLayout::TimeToX(double seconds) const { return FrameToX(seconds * fps_); }

double TimelineLayout::XToTime(double x) const { return XToFrame(x) / fps_; }

double TimelineLayout::PixelsToSeconds(double dx) const { return dx / pixels_per_frame_ / fps_; }

void TimelineLayout::ZoomAround(double x, double factor) {
  assert(factor > 0 && "zoom factor must be positive");
  const double frame = XToFrame(x);
  pixels_per_frame_ = ClampZoom(pixels_per_frame_ * factor);
  left_frame_ = frame - (x - x0_) / pixels_per_frame_;
}

void TimelineLayout::Pan(double dx) { left_frame_ += dx / pixels_per_frame_; }

void TimelineLayout::Fit(double first, double last, double margin_frames) {
  const double frames = std::max(last - first + 2 * margin_frames, 1.0);
  pixels_per_frame_ = ClampZoom(width_ / frames);
  left_frame_ = first - margin_frames;
}

void TimelineLayout::SetRows(double top_y, double row_height, int first_row) {
  assert(row_height > 0 && "rows need a height");
  top_y_ = top_y;
  row_height_ = row_height;
  first_row_ = first_row;
}

double TimelineLayout::RowTop(int row) const { return top_y_ + (row - first_row_) * row_height_; }

double TimelineLayout::RowCenterY(int row) const { return RowTop(row) + 0.5 * row_height_; }

int TimelineLayout::YToRow(double y) const {
  return first_row_ + static_cast<int>(std::floor((y - top_y_) / row_height_));
}

ScreenPoint TimelineLayout::KeyCenter(const DopeKey& key) const {
  return {TimeToX(key.time), RowCenterY(key.row)};
}

int TimelineLayout::KeyAt(std::span<const DopeKey> keys, ScreenPoint p) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < keys.size(); ++i) {
    const ScreenPoint c = KeyCenter(keys[i]);
    const double distance = std::abs(p.x - c.x) + std::abs(p.y - c.y);
    if (distance <= key_radius_ && distance < best_distance) {
      best = static_cast<int>(i);
      best_distance = distance;
    }
  }
  return best;
}

std::vector<int> TimelineLayout::KeysInRect(std::span<const DopeKey> keys, ScreenRect rect) const {
  const double x_min = std::min(rect.a.x, rect.b.x), x_max = std::max(rect.a.x, rect.b.x);
  const double y_min = std::min(rect.a.y, rect.b.y), y_max = std::max(rect.a.y, rect.b.y);
  std::vector<int> inside;
  for (size_t i = 0; i < keys.size(); ++i) {
    const ScreenPoint c = KeyCenter(keys[i]);
    if (c.x >= x_min && c.x <= x_max && c.y >= y_min && c.y <= y_max) {
      inside.push_back(static_cast<int>(i));
    }
  }
  return inside;
}

int TimelineLayout::TickStep(double min_spacing) const {
  constexpr int kMantissas[] = {1, 2, 5};
  for (int power = 1; power <= kMaxTickStep; power *= 10) {
    for (const int mantissa : kMantissas) {
      const int step = mantissa * power;
      if (step * pixels_per_frame_ >= min_spacing) return step;
    }
  }
  return kMaxTickStep;
}

int MinorTickStep(int major_step) {
  int mantissa = major_step;
  while (mantissa >= 10 && mantissa % 10 == 0) mantissa /= 10;
  const int divisions = mantissa == 2 ? 4 : 5;
  return major_step % divisions == 0 ? major_step / divisions : 1;
}

}  // namespace marionette::view
