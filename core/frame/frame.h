// One evaluated frame of a character: what every consumer of a pose needs (the eval and render
// verbs, export, the viewport, the motion trail and the ghosts).
#pragma once

#include <vector>

#include "core/base/math_types.h"
#include "core/skinning/skinning_method.h"

namespace marionette::frame {

struct FrameOptions {
  bool skin = false;  // also skin the meshes (Frame::positions)
  skinning::SkinningMethod method = skinning::SkinningMethod::kLinearBlend;
  // FK and skinning by the float kernels (forward_kinematics_f.h, linear_blend_skinning_f.h,
  // dual_quaternion_skinning_f.h), within their precision contracts of the double result;
  // sampling stays double. `eval --precision float`.
  bool float_kernels = false;
};

// What a pose holds besides its angles (kinematics::Pose): the root translation and the bones'
// translations and scales.
struct PoseOffsets {
  Vec3 root_translation = Vec3::Zero();  // rest-space units, added to every root
  std::vector<Vec3> translations;        // #bones or empty: tails moved in canonical frames
  std::vector<Vec3> scales;              // #bones or empty: scales along the bones' scale axes
};

struct Frame {
  std::vector<Vec3>
      xzx;  // #bones twist-bend-twist angles, degrees (Marionette rigs; empty for glTF)
  Vec3 root_translation = Vec3::Zero();  // rest-space units, added to every root
  std::vector<Vec3> translations;        // #bones or empty: PoseOffsets::translations
  std::vector<Vec3> scales;              // #bones or empty: PoseOffsets::scales
  AffineList transforms;                 // #bones T_i, rest (bind) space -> posed (world) space
  std::vector<Vec3> tips;  // #bones, posed space: a bone's tip (glTF: its joint's position)
  // Per mesh, #V by 3 posed-space vertex positions; empty unless FrameOptions::skin.
  std::vector<MatX3d> positions;
  int dqs_fallbacks = 0;  // vertices that DQS skinned by LBS (a non-rigid bone moves them)
};

}  // namespace marionette::frame
