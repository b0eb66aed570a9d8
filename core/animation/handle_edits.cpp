#include "core/animation/handle_edits.h"

#include <cassert>
#include <cmath>

namespace marionette::animation {
namespace {

HandleType& TypeOf(ChannelHandles* handles, HandleSide side) {
  return side == HandleSide::kIn ? handles->in_type : handles->out_type;
}

HandleOffset& OffsetOf(ChannelHandles* handles, HandleSide side) {
  return side == HandleSide::kIn ? handles->in : handles->out;
}

HandleSide Twin(HandleSide side) {
  return side == HandleSide::kIn ? HandleSide::kOut : HandleSide::kIn;
}

// The side's dt on its own side of the key: ≤ 0 in, ≥ 0 out.
HandleOffset OnItsSide(HandleOffset offset, HandleSide side) {
  if (side == HandleSide::kIn ? offset.dt > 0 : offset.dt < 0) offset.dt = 0;
  return offset;
}

// Stores the current effective offset of one side and gives it `type` (aligned or free).
void Materialise(std::span<Key> keys, size_t k, int channel, HandleSide side, HandleType type) {
  const HandleOffset effective = EffectiveHandle(keys, k, channel, side);
  ChannelHandles* handles = &keys[k].handles[channel];
  TypeOf(handles, side) = type;
  OffsetOf(handles, side) = effective;
}

// `side` turned to point opposite `twin`'s effective offset, keeping its own time extent (its
// length when it is vertical).
void Oppose(std::span<Key> keys, size_t k, int channel, HandleSide side) {
  const HandleOffset twin = EffectiveHandle(keys, k, channel, Twin(side));
  HandleOffset* own = &OffsetOf(&keys[k].handles[channel], side);
  if (twin.dt == 0.0 && twin.dv == 0.0) return;
  if (twin.dt == 0.0) {
    *own = {0.0, -std::copysign(std::hypot(own->dt, own->dv), twin.dv)};
    return;
  }
  const double scale = std::abs(own->dt) / std::abs(twin.dt);
  *own = {-twin.dt * scale, -twin.dv * scale};
}

// Before a conversion changes `side` of key k on every channel: an aligned other side would turn
// with it, so it is made free where it is.
void FreeAlignedTwins(std::span<Key> keys, size_t k, HandleSide side) {
  for (int c = 0; c < 3; ++c) {
    if (TypeOf(&keys[k].handles[c], Twin(side)) == HandleType::kAligned) {
      Materialise(keys, k, c, Twin(side), HandleType::kFree);
    }
  }
}

void SetSides(std::span<Key> keys, size_t k, HandleSide side, HandleType type) {
  FreeAlignedTwins(keys, k, side);
  for (int c = 0; c < 3; ++c) {
    ChannelHandles* handles = &keys[k].handles[c];
    TypeOf(handles, side) = type;
    OffsetOf(handles, side) = {};
  }
}

}  // namespace

void SetHandleType(std::span<Key> keys, size_t k, int channel, HandleSide side, HandleType type) {
  assert(k < keys.size() && channel >= 0 && channel < 3);
  ChannelHandles* handles = &keys[k].handles[channel];
  if (IsComputedHandle(type)) {
    TypeOf(handles, side) = type;
    OffsetOf(handles, side) = {};
    return;
  }
  Materialise(keys, k, channel, side, type);
  if (type == HandleType::kAligned && TypeOf(handles, Twin(side)) == HandleType::kAligned) {
    Oppose(keys, k, channel, HandleSide::kIn);
  }
}

void MoveHandle(std::span<Key> keys, size_t k, int channel, HandleSide side, HandleOffset offset) {
  assert(k < keys.size() && channel >= 0 && channel < 3);
  ChannelHandles* handles = &keys[k].handles[channel];
  const HandleType type = TypeOf(handles, side);
  if (type == HandleType::kAuto || type == HandleType::kAutoClamped) {
    Materialise(keys, k, channel, Twin(side), HandleType::kAligned);
    TypeOf(handles, side) = HandleType::kAligned;
  } else if (type == HandleType::kVector) {
    TypeOf(handles, side) = HandleType::kFree;
  }
  OffsetOf(handles, side) = OnItsSide(offset, side);
  if (TypeOf(handles, Twin(side)) == HandleType::kAligned &&
      TypeOf(handles, side) == HandleType::kAligned) {
    Oppose(keys, k, channel, Twin(side));
  }
}

void ConvertInterpolation(std::span<Key> keys, size_t k, Interpolation target) {
  assert(k < keys.size());
  Key& key = keys[k];
  if (target == Interpolation::kBezier && key.interpolation != Interpolation::kBezier &&
      k + 1 < keys.size()) {
    const bool linear = key.interpolation == Interpolation::kLinear;
    const bool catmull_rom = key.interpolation == Interpolation::kCatmullRom ||
                             key.interpolation == Interpolation::kCubicSpline;
    if (linear || catmull_rom) {
      const HandleType type = linear ? HandleType::kVector : HandleType::kAuto;
      SetSides(keys, k, HandleSide::kOut, type);
      SetSides(keys, k + 1, HandleSide::kIn, type);
    }
  }
  key.interpolation = target;
}

bool HasShapingHandles(Interpolation interpolation) {
  return interpolation == Interpolation::kBezier || interpolation == Interpolation::kCatmullRom ||
         interpolation == Interpolation::kLinear;
}

void MakeSegmentsBezier(std::span<Key> keys) {
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    if (HasShapingHandles(keys[k].interpolation)) {
      ConvertInterpolation(keys, k, Interpolation::kBezier);
    }
  }
}

}  // namespace marionette::animation
