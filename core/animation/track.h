// Editable keyframe tracks: per bone, keys of twist-bend-twist angles (degrees) at times
// (seconds); tracks imported from glTF keep their quaternions instead (Track::quaternion).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::animation {

// How the segment that starts at a key is interpolated (as in Blender: the left key decides).
// On quaternion tracks kLinear is shortest-path slerp, kCubicSpline glTF's CUBICSPLINE (the
// keys' tangents), and kCatmullRom samples as kLinear; kCubicSpline is for quaternion tracks
// only (on an angle track it samples as kCatmullRom). kBezier is for angle tracks only: each
// channel's segment is the cubic Bézier through the left key's out-handle and the right key's
// in-handle (Key::handles, core/animation/key_handles.h); on a quaternion track it samples as
// kLinear.
enum class Interpolation { kCatmullRom, kLinear, kStep, kCubicSpline, kBezier };

// "catmull-rom", "linear", "step", "cubic-spline", "bezier".
std::string_view InterpolationName(Interpolation interpolation);
// Inverse of InterpolationName; false for an unknown name.
bool ParseInterpolation(std::string_view name, Interpolation* interpolation);

// How one side of a key's Bézier handle on one channel is placed (Blender's F-curve handle
// types). The first three are computed from the neighbouring keys whenever the curve is sampled
// (KeyHandlePoints), so they follow every edit; kAligned and kFree keep the offset stored in the
// key. kAutoClamped is the default for new keys.
enum class HandleType {
  kAutoClamped,  // the slope through the neighbours, flat at extremes, never overshooting
  kAuto,         // the Catmull-Rom tangent: a Catmull-Rom segment made Bézier keeps its curve
  kVector,       // a third of the way towards the neighbouring key on its side
  kAligned,      // stored length, direction kept opposite to the other side's
  kFree,         // stored offset
};

// "auto-clamped", "auto", "vector", "aligned", "free".
std::string_view HandleTypeName(HandleType type);
// Inverse of HandleTypeName; false for an unknown name.
bool ParseHandleType(std::string_view name, HandleType* type);

// One side of a key's handle on one channel, relative to the key: dt seconds (≤ 0 for the
// in-handle, ≥ 0 for the out-handle) and dv degrees.
struct HandleOffset {
  double dt = 0.0;
  double dv = 0.0;

  bool operator==(const HandleOffset&) const = default;
};

// A key's Bézier handles on one channel: the in-handle (towards the previous key) and the
// out-handle (towards the next). Offsets are stored only for kAligned and kFree sides; the
// offset of a computed side is kept zero.
struct ChannelHandles {
  HandleType in_type = HandleType::kAutoClamped;
  HandleType out_type = HandleType::kAutoClamped;
  HandleOffset in;
  HandleOffset out;

  bool operator==(const ChannelHandles&) const = default;
};

struct Key {
  double time = 0.0;        // seconds
  Vec3 xzx = Vec3::Zero();  // twist-bend-twist angles, degrees, never wrapped (angle tracks)
  Interpolation interpolation = Interpolation::kCatmullRom;
  // Quaternion tracks: the rotation relative to rest in the bone's canonical frame as
  // (x, y, z, w), normalised when sampled, and for kCubicSpline its in- and out-tangents
  // (per second, as glTF stores them).
  Vec4 rotation = Vec4(0, 0, 0, 1);
  Vec4 in_tangent = Vec4::Zero();
  Vec4 out_tangent = Vec4::Zero();
  // Angle tracks: the Bézier handles of channels θ1, θ2, θ3. Used by the segments on either side
  // that are kBezier (this key's segment takes the out-handles, the previous key's the in-handles).
  std::array<ChannelHandles, 3> handles{};

  bool operator==(const Key&) const = default;
};

struct Track {
  int bone = -1;            // index into the skeleton
  std::vector<Key> keys;    // strictly increasing times
  bool quaternion = false;  // keys hold `rotation` (imported, lossless) instead of `xzx`

  bool operator==(const Track&) const = default;
};

// A key of the root translation: where every root bone moves (rest-space units, added after its
// rotation: kinematics::Pose::root_translation) at a time (seconds).
struct TranslationKey {
  double time = 0.0;
  Vec3 offset = Vec3::Zero();

  bool operator==(const TranslationKey&) const = default;
};

// A key of a bone's translation or scale track (VectorTrack): a 3-vector at a time (seconds).
// kStep holds the value to the next key, kLinear interpolates linearly, kCubicSpline is glTF's
// cubic spline on the keys' tangents (per second, as glTF stores them), and kCatmullRom (keys
// set in the editor) is the lecture's Catmull-Rom on each component; kBezier samples as
// kCatmullRom.
struct VectorKey {
  double time = 0.0;
  Vec3 value = Vec3::Zero();
  Interpolation interpolation = Interpolation::kLinear;
  Vec3 in_tangent = Vec3::Zero();
  Vec3 out_tangent = Vec3::Zero();

  bool operator==(const VectorKey&) const = default;
};

// A bone's translation or scale over time (strictly increasing key times, clamped outside them).
// Translation: where the bone's tail moves in its canonical frame, rest-space units (zero at
// rest). Scale: the bone's scale along its scale axes (rig::Bone::scale_axes), one at rest.
// Both act before the bone's rotation: kinematics::Pose.
struct VectorTrack {
  int bone = -1;
  std::vector<VectorKey> keys;

  bool operator==(const VectorTrack&) const = default;
};

// A clip: a set of tracks, at most one per bone, the bones' translation and scale tracks (at
// most one of each per bone), and the root translation.
struct Clip {
  std::string name;
  std::vector<Track> tracks;
  std::vector<VectorTrack> translations;
  std::vector<VectorTrack> scales;
  // Strictly increasing times, linear between keys and clamped outside them; empty: no
  // translation. Keyframe files written before bones had translation tracks hold it; importers
  // write translation tracks instead.
  std::vector<TranslationKey> root_translation;

  // [first key time, last key time] over all tracks (rotation, translation, scale) and the root
  // translation; (0, 0) for a clip without keys. KeyCount counts the rotation tracks' keys only.
  double StartTime() const;
  double EndTime() const;
  int KeyCount() const;
  // The track of `bone`, or nullptr.
  const Track* FindTrack(int bone) const;
  // The translation (scale) track of `bone`, or nullptr.
  const VectorTrack* FindTranslation(int bone) const;
  const VectorTrack* FindScale(int bone) const;
  // Whether any bone has a translation (scale) track.
  bool has_translations() const { return !translations.empty(); }
  bool has_scales() const { return !scales.empty(); }

  bool operator==(const Clip&) const = default;
};

// Keys within this many seconds of a time count as keys at that time, everywhere (sampling,
// editing, the dope sheet): half a microsecond, far below a frame at any rate and far above the
// rounding of frame / fps.
inline constexpr double kSameKeyTime = 5e-7;

// The earliest key time after t (the latest before t) over all of the clip's tracks (rotation,
// translation and scale); keys
// within kSameKeyTime of t do not count. Nothing when there is no such key.
std::optional<double> NextKeyTime(const Clip& clip, double t);
std::optional<double> PreviousKeyTime(const Clip& clip, double t);

}  // namespace marionette::animation
