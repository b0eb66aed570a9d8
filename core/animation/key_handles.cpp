#include "core/animation/key_handles.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace marionette::animation {
namespace {

double Value(std::span<const Key> keys, size_t k, int channel) { return keys[k].xzx[channel]; }

// A third of the segment on `side` of key k (seconds, > 0), the other side's for an end key, 0
// for a single key.
double ThirdOfSegment(std::span<const Key> keys, size_t k, HandleSide side) {
  const bool has_before = k > 0, has_after = k + 1 < keys.size();
  if (side == HandleSide::kIn && has_before) return (keys[k].time - keys[k - 1].time) / 3;
  if (side == HandleSide::kOut && has_after) return (keys[k + 1].time - keys[k].time) / 3;
  if (has_after) return (keys[k + 1].time - keys[k].time) / 3;
  if (has_before) return (keys[k].time - keys[k - 1].time) / 3;
  return 0.0;
}

// The tangent of an auto or auto-clamped side (degrees per second).
double ComputedSlope(std::span<const Key> keys, size_t k, int channel, HandleType type) {
  const size_t n = keys.size();
  if (n < 2) return 0.0;
  if (type == HandleType::kAuto) {
    const size_t before = k == 0 ? 0 : k - 1, after = k + 1 == n ? k : k + 1;
    return (Value(keys, after, channel) - Value(keys, before, channel)) /
           (keys[after].time - keys[before].time);
  }
  if (k == 0 || k + 1 == n) return 0.0;
  return AutoClampedSlope(keys[k - 1].time, Value(keys, k - 1, channel), keys[k].time,
                          Value(keys, k, channel), keys[k + 1].time, Value(keys, k + 1, channel));
}

HandleOffset ComputedOffset(std::span<const Key> keys, size_t k, int channel, HandleSide side,
                            HandleType type) {
  const double sign = side == HandleSide::kIn ? -1.0 : 1.0;
  if (type == HandleType::kVector) {
    const bool has = side == HandleSide::kIn ? k > 0 : k + 1 < keys.size();
    if (!has) return {};
    const size_t other = side == HandleSide::kIn ? k - 1 : k + 1;
    return {(keys[other].time - keys[k].time) / 3,
            (Value(keys, other, channel) - Value(keys, k, channel)) / 3};
  }
  const double dt = sign * ThirdOfSegment(keys, k, side);
  return {dt, dt * ComputedSlope(keys, k, channel, type)};
}

// An aligned side facing `twin` (the other side's effective offset): opposite to it, with the
// stored time extent (a third of the segment when that is zero).
HandleOffset AlignedOffset(std::span<const Key> keys, size_t k, HandleSide side,
                           const HandleOffset& stored, const HandleOffset& twin) {
  if (twin.dt == 0.0) {
    if (twin.dv == 0.0) return stored;
    return {0.0, -std::copysign(std::hypot(stored.dt, stored.dv), twin.dv)};
  }
  const double extent = stored.dt != 0.0 ? std::abs(stored.dt) : ThirdOfSegment(keys, k, side);
  const double scale = extent / std::abs(twin.dt);
  return {-twin.dt * scale, -twin.dv * scale};
}

HandleOffset OwnOffset(std::span<const Key> keys, size_t k, int channel, HandleSide side) {
  const ChannelHandles& handles = keys[k].handles[channel];
  const HandleType type = side == HandleSide::kIn ? handles.in_type : handles.out_type;
  if (IsComputedHandle(type)) return ComputedOffset(keys, k, channel, side, type);
  return side == HandleSide::kIn ? handles.in : handles.out;
}

}  // namespace

bool IsComputedHandle(HandleType type) {
  return type == HandleType::kAutoClamped || type == HandleType::kAuto ||
         type == HandleType::kVector;
}

HandleOffset EffectiveHandle(std::span<const Key> keys, size_t k, int channel, HandleSide side) {
  assert(k < keys.size() && channel >= 0 && channel < 3);
  const ChannelHandles& handles = keys[k].handles[channel];
  const bool in = side == HandleSide::kIn;
  const HandleType type = in ? handles.in_type : handles.out_type;
  const HandleType twin_type = in ? handles.out_type : handles.in_type;
  if (type != HandleType::kAligned || twin_type == HandleType::kAligned) {
    return OwnOffset(keys, k, channel, side);
  }
  const HandleSide twin_side = in ? HandleSide::kOut : HandleSide::kIn;
  return AlignedOffset(keys, k, side, in ? handles.in : handles.out,
                       OwnOffset(keys, k, channel, twin_side));
}

HandlePoints KeyHandlePoints(std::span<const Key> keys, size_t k, int channel) {
  const double t = keys[k].time, v = Value(keys, k, channel);
  const HandleOffset in = EffectiveHandle(keys, k, channel, HandleSide::kIn);
  const HandleOffset out = EffectiveHandle(keys, k, channel, HandleSide::kOut);
  return {{t + in.dt, v + in.dv}, {t + out.dt, v + out.dv}};
}

BezierSegment ChannelSegment(std::span<const Key> keys, size_t k, int channel) {
  assert(k + 1 < keys.size());
  const HandleOffset out = EffectiveHandle(keys, k, channel, HandleSide::kOut);
  const HandleOffset in = EffectiveHandle(keys, k + 1, channel, HandleSide::kIn);
  const CurvePoint p0{keys[k].time, Value(keys, k, channel)};
  const CurvePoint p1{keys[k + 1].time, Value(keys, k + 1, channel)};
  return MonotoneInTime(
      {p0, {p0.time + out.dt, p0.value + out.dv}, {p1.time + in.dt, p1.value + in.dv}, p1});
}

}  // namespace marionette::animation
