#include "core/view/rotation_rings.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace marionette::view {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A ring's curve on screen: its points' pixels, whether each projects, and per segment (point i
// to i + 1, the last closing the ring) whether it is on the front half.
struct ProjectedRing {
  std::vector<Eigen::Vector2d> pixels;
  std::vector<bool> visible;
  std::vector<bool> front_segment;
};

ProjectedRing Project(const Ring& ring, const OrbitCamera& camera, double width, double height,
                      int count) {
  const std::vector<Vec3> points = RingPoints(ring, count);
  ProjectedRing out;
  for (const Vec3& p : points) {
    const std::optional<Eigen::Vector3d> s = camera.WorldToScreen(p, width, height);
    out.visible.push_back(s.has_value());
    out.pixels.push_back(s ? Eigen::Vector2d(s->x(), s->y()) : Eigen::Vector2d::Zero());
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3 middle = 0.5 * (points[i] + points[(i + 1) % points.size()]);
    out.front_segment.push_back(OnFrontHalf(ring, middle, camera.Eye()));
  }
  return out;
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// The smallest screen distance from p to the ring's front (or back) segments that project.
double DistanceToHalf(const ProjectedRing& ring, const Eigen::Vector2d& p, bool front) {
  double best = kInfinity;
  const size_t n = ring.pixels.size();
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    if (!ring.visible[i] || !ring.visible[j] || ring.front_segment[i] != front) continue;
    best = std::min(best, DistanceToSegment(p, ring.pixels[i], ring.pixels[j]));
  }
  return best;
}

}  // namespace

std::array<Ring, 3> AxisRings(const Vec3& centre, const Mat3& frame, double radius_pixels,
                              const OrbitCamera& camera, double height) {
  const double depth = std::max((centre - camera.Eye()).dot(camera.Forward()), camera.Near());
  const double radius = radius_pixels * camera.MetresPerPixel(depth, height);
  std::array<Ring, 3> rings;
  for (int axis = 0; axis < 3; ++axis) {
    rings[static_cast<size_t>(axis)] = {centre, frame.col(axis).normalized(), radius};
  }
  return rings;
}

std::vector<Vec3> RingPoints(const Ring& ring, int count) {
  assert(count >= 3 && "a ring needs at least three points");
  const Vec3 axis = ring.axis.normalized();
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Vec3 u = axis.cross(Vec3::Unit(least)).normalized();
  const Vec3 v = axis.cross(u);
  std::vector<Vec3> points;
  points.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = 2 * std::numbers::pi * k / count;
    points.push_back(ring.centre + ring.radius * (std::cos(t) * u + std::sin(t) * v));
  }
  return points;
}

bool OnFrontHalf(const Ring& ring, const Vec3& p, const Vec3& eye) {
  const Vec3 to_eye = eye - ring.centre;
  // A ring facing the eye has no back half: a small tolerance keeps rounding out of it.
  return (p - ring.centre).dot(to_eye) >= -1e-9 * ring.radius * to_eye.norm();
}

int PickRing(const std::vector<Ring>& rings, const OrbitCamera& camera, double x, double y,
             double width, double height, double radius_pixels, int count) {
  const Eigen::Vector2d mouse(x, y);
  int front_hit = -1, back_hit = -1;
  double front_best = radius_pixels, back_best = radius_pixels;
  for (size_t i = 0; i < rings.size(); ++i) {
    const ProjectedRing projected = Project(rings[i], camera, width, height, count);
    const double front = DistanceToHalf(projected, mouse, true);
    const double back = DistanceToHalf(projected, mouse, false);
    if (front <= front_best) {
      front_best = front;
      front_hit = static_cast<int>(i);
    }
    if (back <= back_best) {
      back_best = back;
      back_hit = static_cast<int>(i);
    }
  }
  return front_hit >= 0 ? front_hit : back_hit;
}

std::optional<Eigen::Vector2d> RingGrabPoint(const std::vector<Ring>& rings, int index,
                                             const OrbitCamera& camera, double width, double height,
                                             int count) {
  assert(index >= 0 && index < static_cast<int>(rings.size()) && "no such ring");
  std::vector<ProjectedRing> projected;
  for (const Ring& ring : rings) projected.push_back(Project(ring, camera, width, height, count));
  const ProjectedRing& own = projected[static_cast<size_t>(index)];
  const std::vector<Vec3> points = RingPoints(rings[static_cast<size_t>(index)], count);
  std::optional<Eigen::Vector2d> best;
  double best_clearance = -1;
  for (size_t k = 0; k < points.size(); ++k) {
    if (!own.visible[k] ||
        !OnFrontHalf(rings[static_cast<size_t>(index)], points[k], camera.Eye())) {
      continue;
    }
    double clearance = kInfinity;
    for (size_t other = 0; other < projected.size(); ++other) {
      if (static_cast<int>(other) == index) continue;
      clearance = std::min({clearance, DistanceToHalf(projected[other], own.pixels[k], true),
                            DistanceToHalf(projected[other], own.pixels[k], false)});
    }
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best = own.pixels[k];
    }
  }
  return best;
}

}  // namespace marionette::view
