#include "core/animation/catmull_rom.h"

#include <cassert>

namespace marionette::animation {

Vec3 CatmullRomTangent(std::span<const Key> keys, size_t k) {
  assert(keys.size() >= 2 && k < keys.size());
  const size_t before = k == 0 ? 0 : k - 1;
  const size_t after = k + 1 == keys.size() ? k : k + 1;
  return (keys[after].xzx - keys[before].xzx) / (keys[after].time - keys[before].time);
}

Vec3 HermiteValue(double s, double delta, const Vec3& p0, const Vec3& m0, const Vec3& p1,
                  const Vec3& m1) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1;
  const double h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2;
  const double h11 = s3 - s2;
  return h00 * p0 + (h10 * delta) * m0 + h01 * p1 + (h11 * delta) * m1;
}

Vec3 CatmullRomSegment(std::span<const Key> keys, size_t k, double t) {
  assert(k + 1 < keys.size());
  const double delta = keys[k + 1].time - keys[k].time;
  const double s = (t - keys[k].time) / delta;
  return HermiteValue(s, delta, keys[k].xzx, CatmullRomTangent(keys, k), keys[k + 1].xzx,
                      CatmullRomTangent(keys, k + 1));
}

}  // namespace marionette::animation
