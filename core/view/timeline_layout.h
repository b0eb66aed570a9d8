// TimelineLayout: where frames and dope sheet rows are on the screen, for the timeline panel,
// and which keys lie under a point or inside a rectangle. GUI-free: the panel feeds it screen
// pixels (x to the right, y down) and draws what it says.
//
// Time runs along x: the time area starts at screen x `x0`, where frame `left_frame` (fractional)
// is shown, at `pixels_per_frame`; frame f is at f / fps seconds. Rows run down from `top_y`,
// `row_height` pixels each, with row `first_row` drawn first (rows scroll in whole rows).
#pragma once

#include <span>
#include <vector>

namespace marionette::view {

// A point on the screen, pixels.
struct ScreenPoint {
  double x = 0.0;
  double y = 0.0;
};

// A rectangle on the screen given by two opposite corners in any order, pixels.
struct ScreenRect {
  ScreenPoint a;
  ScreenPoint b;
};

// A key diamond on the dope sheet: its row (0 = the sheet's first row) and its time (seconds).
struct DopeKey {
  int row = 0;
  double time = 0.0;
};

class TimelineLayout {
 public:
  // Zoom limits, screen pixels per frame.
  static constexpr double kMinPixelsPerFrame = 0.05;
  static constexpr double kMaxPixelsPerFrame = 200.0;

  // fps > 0; the time area spans screen x in [x0, x0 + width]; pixels_per_frame is clamped to
  // the zoom limits.
  TimelineLayout(double fps, double x0, double width, double left_frame, double pixels_per_frame);

  double fps() const { return fps_; }
  double x0() const { return x0_; }
  double width() const { return width_; }
  double left_frame() const { return left_frame_; }
  double pixels_per_frame() const { return pixels_per_frame_; }

  // --- time along x ---------------------------------------------------------------------
  double FrameToX(double frame) const;
  // The fractional frame at screen x.
  double XToFrame(double x) const;
  // The whole frame nearest to screen x; a half frame rounds up (to the later frame).
  int XToNearestFrame(double x) const;
  double TimeToX(double seconds) const;
  double XToTime(double x) const;
  // A horizontal distance in pixels as a duration in seconds.
  double PixelsToSeconds(double dx) const;
  // The fractional frame at the right edge of the time area.
  double RightFrame() const { return XToFrame(x0_ + width_); }

  // Multiplies the zoom by `factor` (> 0; the result clamped to the limits), keeping the frame
  // under screen x where it is.
  void ZoomAround(double x, double factor);
  // Moves the view by dx pixels (positive: later frames come into view).
  void Pan(double dx);
  // Shows frames [first, last] across the width with `margin_frames` on each side.
  void Fit(double first, double last, double margin_frames);

  // --- rows along y ---------------------------------------------------------------------
  // Rows start at screen y `top_y`, each `row_height` (> 0) pixels; `first_row` is drawn at top.
  void SetRows(double top_y, double row_height, int first_row);
  int first_row() const { return first_row_; }
  double row_height() const { return row_height_; }
  double RowTop(int row) const;
  double RowCenterY(int row) const;
  // The row at screen y (may be outside the sheet's rows: negative or past the last).
  int YToRow(double y) const;

  // --- hit testing ----------------------------------------------------------------------
  // A key's diamond: the points with |dx| + |dy| ≤ radius pixels around its centre.
  void SetKeyRadius(double radius) { key_radius_ = radius; }
  double key_radius() const { return key_radius_; }
  ScreenPoint KeyCenter(const DopeKey& key) const;
  // The index of the key whose diamond contains p (the nearest centre when several do), or -1.
  int KeyAt(std::span<const DopeKey> keys, ScreenPoint p) const;
  // The indices, in order, of the keys whose centres lie inside the rectangle (edges included).
  std::vector<int> KeysInRect(std::span<const DopeKey> keys, ScreenRect rect) const;

  // --- ruler ticks ----------------------------------------------------------------------
  // The step in frames between labelled ticks: the smallest of 1, 2, 5, 10, 20, 50, ... whose
  // spacing is at least `min_spacing` pixels (a label's width plus a gap).
  int TickStep(double min_spacing) const;

 private:
  double fps_;
  double x0_;
  double width_;
  double left_frame_;
  double pixels_per_frame_;
  double top_y_ = 0.0;
  double row_height_ = 1.0;
  int first_row_ = 0;
  double key_radius_ = 5.0;
};

// The step in frames between unlabelled ticks within a labelled step of {1, 2, 5}·10^k frames:
// a fifth of 1·10^k and 5·10^k, a quarter of 2·10^k, never below one frame.
int MinorTickStep(int major_step);

}  // namespace marionette::view
