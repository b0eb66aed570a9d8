#include "core/view/picking.h"

#include <algorithm>
#include <cassert>
#include <optional>

namespace marionette::view {
namespace {

// A candidate hit: NDC depth (increasing with the distance from the camera), screen distance.
struct Hit {
  double depth = 0.0;
  double pixels = 0.0;
  int index = -1;
};

bool Before(const Hit& a, const Hit& b) {
  if (a.depth != b.depth) return a.depth < b.depth;
  if (a.pixels != b.pixels) return a.pixels < b.pixels;
  return a.index < b.index;
}

void Keep(const Hit& hit, Hit& best) {
  if (best.index < 0 || Before(hit, best)) best = hit;
}

void CheckViewport([[maybe_unused]] double width, [[maybe_unused]] double height,
                   [[maybe_unused]] double radius_pixels) {
  assert(width > 0.0 && height > 0.0 && "viewport must not be empty");
  assert(radius_pixels >= 0.0 && "pick radius must not be negative");
}

// Shrinks [t0, t1] to where s(t) = sa + t (sb − sa) ≥ 0; false when nothing remains.
bool ClipToHalfLine(double sa, double sb, double& t0, double& t1) {
  if (sa < 0.0 && sb < 0.0) return false;
  if (sa < 0.0) t0 = std::max(t0, sa / (sa - sb));
  if (sb < 0.0) t1 = std::min(t1, sa / (sa - sb));
  return t0 <= t1;
}

// The part of segment a -> b whose camera depth lies in [near, far], as parameters (t0, t1) of
// a + t (b − a); nothing when no part does. Depth is affine in t.
std::optional<Eigen::Vector2d> ClipToDepthRange(const Vec3& a, const Vec3& b,
                                                const OrbitCamera& camera) {
  const Vec3 forward = camera.Forward();
  const double da = forward.dot(a - camera.Eye());
  const double db = forward.dot(b - camera.Eye());
  double t0 = 0.0, t1 = 1.0;
  if (!ClipToHalfLine(da - camera.Near(), db - camera.Near(), t0, t1)) return std::nullopt;
  if (!ClipToHalfLine(camera.Far() - da, camera.Far() - db, t0, t1)) return std::nullopt;
  return Eigen::Vector2d(t0, t1);
}

// Parameter s in [0, 1] of the point of screen segment p -> q nearest to c.
double NearestParameter(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                        const Eigen::Vector2d& c) {
  const Eigen::Vector2d pq = q - p;
  const double length2 = pq.squaredNorm();
  if (length2 == 0.0) return 0.0;
  return std::clamp((c - p).dot(pq) / length2, 0.0, 1.0);
}

// The hit of one clipped segment, if it passes within radius_pixels. NDC depth is affine in
// screen position along a projected line, so it is interpolated with the screen parameter.
std::optional<Hit> SegmentHit(const Vec3& a, const Vec3& b, const OrbitCamera& camera,
                              const Eigen::Vector2d& cursor, double width, double height,
                              double radius_pixels) {
  const std::optional<Eigen::Vector2d> range = ClipToDepthRange(a, b, camera);
  if (!range) return std::nullopt;
  const std::optional<Vec3> p = camera.WorldToScreen(a + (*range)[0] * (b - a), width, height);
  const std::optional<Vec3> q = camera.WorldToScreen(a + (*range)[1] * (b - a), width, height);
  if (!p || !q) return std::nullopt;
  const double s = NearestParameter(p->head<2>(), q->head<2>(), cursor);
  const Vec3 nearest = (1.0 - s) * *p + s * *q;
  const double pixels = (nearest.head<2>() - cursor).norm();
  if (pixels > radius_pixels) return std::nullopt;
  return Hit{nearest.z(), pixels, -1};
}

}  // namespace

int PickSegment(const std::vector<Vec3>& tails, const std::vector<Vec3>& tips,
                const OrbitCamera& camera, double x, double y, double width, double height,
                double radius_pixels) {
  assert(tails.size() == tips.size() && "one tip per tail");
  CheckViewport(width, height, radius_pixels);
  const Eigen::Vector2d cursor(x, y);
  Hit best;
  for (size_t i = 0; i < std::min(tails.size(), tips.size()); ++i) {
    std::optional<Hit> hit =
        SegmentHit(tails[i], tips[i], camera, cursor, width, height, radius_pixels);
    if (!hit) continue;
    hit->index = static_cast<int>(i);
    Keep(*hit, best);
  }
  return best.index;
}

int PickPoint(const std::vector<Vec3>& points, const OrbitCamera& camera, double x, double y,
              double width, double height, double radius_pixels) {
  CheckViewport(width, height, radius_pixels);
  const Eigen::Vector2d cursor(x, y);
  Hit best;
  for (size_t i = 0; i < points.size(); ++i) {
    const std::optional<Vec3> screen = camera.WorldToScreen(points[i], width, height);
    if (!screen || screen->z() < -1.0 || screen->z() > 1.0) continue;
    const double pixels = (screen->head<2>() - cursor).norm();
    if (pixels > radius_pixels) continue;
    Keep(Hit{screen->z(), pixels, static_cast<int>(i)}, best);
  }
  return best.index;
}

}  // namespace marionette::view
