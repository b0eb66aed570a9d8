#include "core/gltf/gltf_sampling.h"

#include <algorithm>
#include <vector>

namespace marionette::gltf {
namespace {

using io::GltfInterpolation;

// The segment [k, k + 1] holding t and the fraction s in [0, 1]; k = −1 before the first key,
// k = #keys − 1 after the last (then s is unused).
struct Segment {
  int k = 0;
  double s = 0;
  double dt = 0;  // t_{k+1} − t_k, seconds
};

Segment Locate(const std::vector<double>& times, double t) {
  const int n = static_cast<int>(times.size());
  if (n == 0 || t <= times.front()) return {-1, 0, 0};
  if (t >= times.back()) return {n - 1, 0, 0};
  const int k =
      static_cast<int>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double dt = times[static_cast<size_t>(k + 1)] - times[static_cast<size_t>(k)];
  return {k, (t - times[static_cast<size_t>(k)]) / dt, dt};
}

// Row `key` of the values as a vector of `size` numbers: for CUBICSPLINE, part 0 = in-tangent,
// 1 = value, 2 = out-tangent; otherwise part must be 1.
Eigen::VectorXd Row(const io::GltfChannel& channel, int key, int part) {
  const bool cubic = channel.interpolation == GltfInterpolation::kCubicSpline;
  const Eigen::Index row = cubic ? 3 * key + part : key;
  return channel.values.row(row).transpose();
}

Eigen::VectorXd Value(const io::GltfChannel& channel, int key) { return Row(channel, key, 1); }

// Hermite basis on values and Δ-scaled tangents (glTF Appendix C).
Eigen::VectorXd CubicSpline(const io::GltfChannel& channel, const Segment& g) {
  const double s = g.s, s2 = s * s, s3 = s2 * s;
  const Eigen::VectorXd v0 = Value(channel, g.k), v1 = Value(channel, g.k + 1);
  const Eigen::VectorXd b0 = Row(channel, g.k, 2), a1 = Row(channel, g.k + 1, 0);
  return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * g.dt * b0 + (-2 * s3 + 3 * s2) * v1 +
         (s3 - s2) * g.dt * a1;
}

Quat ToQuat(const Eigen::VectorXd& xyzw) { return Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]); }

}  // namespace

Vec3 SampleVec3(const io::GltfChannel& channel, double t) {
  const Segment g = Locate(channel.times, t);
  const int last = static_cast<int>(channel.times.size()) - 1;
  if (g.k < 0) return Value(channel, 0).head<3>();
  if (g.k == last) return Value(channel, last).head<3>();
  switch (channel.interpolation) {
    case GltfInterpolation::kStep:
      return Value(channel, g.k).head<3>();
    case GltfInterpolation::kLinear:
      return ((1 - g.s) * Value(channel, g.k) + g.s * Value(channel, g.k + 1)).head<3>();
    case GltfInterpolation::kCubicSpline:
      return CubicSpline(channel, g).head<3>();
  }
  return Vec3::Zero();
}

Quat SampleRotation(const io::GltfChannel& channel, double t) {
  const Segment g = Locate(channel.times, t);
  const int last = static_cast<int>(channel.times.size()) - 1;
  if (g.k < 0) return ToQuat(Value(channel, 0)).normalized();
  if (g.k == last) return ToQuat(Value(channel, last)).normalized();
  switch (channel.interpolation) {
    case GltfInterpolation::kStep:
      return ToQuat(Value(channel, g.k)).normalized();
    case GltfInterpolation::kLinear: {
      const Quat a = ToQuat(Value(channel, g.k)).normalized();
      Quat b = ToQuat(Value(channel, g.k + 1)).normalized();
      if (a.dot(b) < 0) b.coeffs() = -b.coeffs();  // the shortest path
      return a.slerp(g.s, b).normalized();
    }
    case GltfInterpolation::kCubicSpline:
      return ToQuat(CubicSpline(channel, g)).normalized();
  }
  return Quat::Identity();
}

}  // namespace marionette::gltf
