// Evaluating a Marionette rig at a time, as a job in the manner of ozz-animation: explicit inputs
// and an output, validated, then run. The one place where a clip becomes transforms, tips and
// skinned vertices (SampleClip, SampleClipTranslations, SampleClipScales, ForwardKinematics,
// TransformedTips, SkinMesh).
#pragma once

#include <optional>
#include <span>

#include "core/animation/compiled_clip.h"
#include "core/animation/track.h"
#include "core/frame/frame.h"
#include "core/kinematics/forward_kinematics_f.h"
#include "core/rig/rig.h"

namespace marionette::frame {

struct FloatRig;

struct EvaluateFrameJob {
  // Inputs.
  const rig::Rig* rig = nullptr;
  // The animation sampled at `time` (seconds); unused when `pose` is set.
  const animation::Clip* clip = nullptr;
  double time = 0.0;
  // A pose given directly instead of a clip: #bones xzx angles (degrees) and the root
  // translation and bone translations and scales (each #bones or empty).
  std::optional<std::span<const Vec3>> pose{};
  PoseOffsets offsets{};
  FrameOptions options{};
  // With options.float_kernels: the rig prepared for them (float_rig.h), or null to prepare it
  // for this call.
  const FloatRig* float_rig = nullptr;
  // With options.float_kernels and a clip: `clip` compiled for #bones of the rig
  // (compiled_clip.h), sampled in float (quaternion tracks straight to their rotations), or null
  // to sample `clip` by the double reference; *cursors its playback cursors, updated (null: each
  // sample searches for its segments).
  const animation::CompiledClip* compiled_clip = nullptr;
  animation::ClipCursors* cursors = nullptr;
  // Output: every field of *output is overwritten.
  Frame* output = nullptr;

  // True when the inputs can be evaluated: rig and output set, a clip or a pose (#bones entries,
  // finite), a finite time, and weights for every mesh vertex (or none) when skinning.
  bool Validate() const;
  // Validates, then evaluates into *output; false (and *output untouched) when invalid.
  bool Run() const;

 private:
  // compiled_clip at `time` into out->xzx and the offsets (root translation, translations,
  // scales), the local rotations into *rotations (quaternion tracks' straight from their
  // quaternion; times the scale matrix for a scaled bone).
  void SampleCompiled(Frame* out, kinematics::RotationBlocksF* rotations) const;
  // The float kernels' FK (from the local rotations and out's root translation and
  // translations) and skinning into *out.
  void RunFloat(const kinematics::RotationBlocksF& rotations, const FloatRig* prepared,
                Frame* out) const;
};

// `rig` with `clip` at `t` seconds (asserts the inputs are valid).
Frame EvaluateFrame(const rig::Rig& rig, const animation::Clip& clip, double t,
                    const FrameOptions& options = {}, const FloatRig* float_rig = nullptr);
// The same sampled from `compiled` (`clip` compiled, float kernels only) with *cursors (or null).
Frame EvaluateFrame(const rig::Rig& rig, const animation::Clip& clip,
                    const animation::CompiledClip& compiled, animation::ClipCursors* cursors,
                    double t, const FrameOptions& options, const FloatRig* float_rig);

// `rig` in the pose `xzx` (#bones, degrees) with `offsets` (asserts as above).
Frame EvaluatePose(const rig::Rig& rig, std::span<const Vec3> xzx, const PoseOffsets& offsets = {},
                   const FrameOptions& options = {}, const FloatRig* float_rig = nullptr);

}  // namespace marionette::frame
