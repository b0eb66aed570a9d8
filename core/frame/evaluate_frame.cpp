#include "core/frame/evaluate_frame.h"

#include <cassert>
#include <cmath>
#include <optional>

#include "core/animation/sample_track.h"
#include "core/animation/sample_vector_track.h"
#include "core/frame/float_rig.h"
#include "core/kinematics/euler_angles_to_rotations_f.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/forward_kinematics_f.h"
#include "core/kinematics/rotation_to_euler_angles.h"
#include "core/kinematics/transformed_tips.h"
#include "core/skinning/dual_quaternion_skinning_f.h"
#include "core/skinning/linear_blend_skinning_f.h"
#include "core/skinning/skin_mesh.h"

namespace marionette::frame {
namespace {

bool AllFinite(std::span<const Vec3> values) {
  for (const Vec3& v : values) {
    if (!v.allFinite()) return false;
  }
  return true;
}

// Empty, or #bones finite entries.
bool ValidList(const std::vector<Vec3>& values, int bone_count) {
  return values.empty() || (static_cast<int>(values.size()) == bone_count && AllFinite(values));
}

// The pose FK takes: the frame's angles and offsets.
kinematics::Pose FramePose(const Frame& frame) {
  kinematics::Pose pose = kinematics::PoseFromEulerAngles(frame.xzx);
  pose.root_translation = frame.root_translation;
  pose.translations = frame.translations;
  pose.scales = frame.scales;
  return pose;
}

// Each scaled bone's lane of *rotations times its scale matrix (R_i · K_i).
void ScaleRotations(const rig::Skeleton& skeleton, const std::vector<Vec3>& scales,
                    kinematics::RotationBlocksF* rotations) {
  for (size_t i = 0; i < scales.size(); ++i) {
    if (scales[i] == Vec3::Ones()) continue;
    const Quat& axes = skeleton.bone(static_cast<int>(i)).scale_axes;
    kinematics::ScaleRotationF(static_cast<int>(i), kinematics::ScaleMatrix(axes, scales[i]),
                               rotations);
  }
}

}  // namespace

bool EvaluateFrameJob::Validate() const {
  if (rig == nullptr || output == nullptr) return false;
  if (pose) {
    const int n = rig->skeleton.size();
    if (static_cast<int>(pose->size()) != n || !AllFinite(*pose)) return false;
    if (!offsets.root_translation.allFinite()) return false;
    if (!ValidList(offsets.translations, n) || !ValidList(offsets.scales, n)) return false;
  } else if (clip == nullptr || !std::isfinite(time)) {
    return false;
  }
  if (!options.skin || !rig->has_mesh() || rig->weights.empty()) return true;
  return rig->weights.vertex_count() == rig->mesh.vertex_count();
}

void EvaluateFrameJob::SampleCompiled(Frame* out, kinematics::RotationBlocksF* rotations) const {
  const int n = rig->skeleton.size();
  assert(compiled_clip->bone_count() == n && "compiled for another skeleton");
  animation::ClipCursors own;
  animation::ClipCursors& c = cursors != nullptr ? *cursors : own;
  if (static_cast<int>(c.size()) != n) c.assign(static_cast<size_t>(n), 0);
  // Rotations from the angles less their whole turns (float resolves those to 1e-5°, whatever
  // the keys' winding); the angles written are their sum, in double.
  std::vector<Float4> samples(static_cast<size_t>(n)), turns(static_cast<size_t>(n)),
      angles(static_cast<size_t>(n));
  for (int b = 0; b < n; ++b) {
    const size_t i = static_cast<size_t>(b);
    samples[i] = compiled_clip->Sample(b, time, &c[i], &turns[i]);
    if (!compiled_clip->quaternion(b)) angles[i] = samples[i];
  }
  kinematics::EulerAnglesToRotationsF(angles, rotations);  // quaternion bones: 0°, set below
  out->xzx.resize(static_cast<size_t>(n));
  for (int b = 0; b < n; ++b) {
    const size_t i = static_cast<size_t>(b);
    const Float4 &s = samples[i], &w = turns[i];
    if (compiled_clip->quaternion(b)) {  // the angles as SampleTrack gives them
      const Mat3 r = Quat(s[3], s[0], s[1], s[2]).normalized().toRotationMatrix();
      kinematics::SetRotationF(b, r, rotations);
      out->xzx[i] = kinematics::RotationToEulerAngles(r);
    } else {
      out->xzx[i] = Vec3(s[0], s[1], s[2]) + Vec3(w[0], w[1], w[2]);
    }
  }
  out->root_translation = compiled_clip->RootTranslation(time);
  compiled_clip->Translations(time, &out->translations);
  compiled_clip->Scales(time, &out->scales);
  ScaleRotations(rig->skeleton, out->scales, rotations);
}

void EvaluateFrameJob::RunFloat(const kinematics::RotationBlocksF& rotations,
                                const FloatRig* prepared, Frame* out) const {
  std::optional<FloatRig> own;
  if (prepared == nullptr) prepared = &own.emplace(MakeFloatRig(*rig, options.skin));
  AffineFList transforms;
  kinematics::ForwardKinematicsF(prepared->skeleton, rotations, out->root_translation, &transforms,
                                 out->translations);
  out->transforms.clear();
  for (const AffineF& t : transforms) out->transforms.push_back(t.ToAffine());
  out->tips = kinematics::TransformedTips(rig->skeleton, out->transforms);
  if (!options.skin || !rig->has_mesh()) return;
  assert(prepared->skin.vertex_count == rig->mesh.vertex_count() && "prepared without its skin");
  MatX3f positions;
  if (options.method == skinning::SkinningMethod::kDualQuaternion) {
    out->dqs_fallbacks =
        skinning::DualQuaternionSkinningF(prepared->skin, transforms, &positions, nullptr);
  } else {
    skinning::LinearBlendSkinningF(prepared->skin, transforms, &positions, nullptr);
  }
  out->positions.push_back(positions.cast<double>());
}

bool EvaluateFrameJob::Run() const {
  if (!Validate()) return false;
  Frame& out = *output;
  out.positions.clear();
  out.dqs_fallbacks = 0;
  if (options.float_kernels && !pose && compiled_clip != nullptr) {
    kinematics::RotationBlocksF rotations;
    SampleCompiled(&out, &rotations);
    RunFloat(rotations, float_rig, &out);
    return true;
  }
  const int n = rig->skeleton.size();
  if (pose) {
    out.xzx.assign(pose->begin(), pose->end());
    out.root_translation = offsets.root_translation;
    out.translations = offsets.translations;
    out.scales = offsets.scales;
  } else {
    animation::SampleClip(*clip, time, n, &out.xzx);
    out.root_translation = animation::SampleRootTranslation(*clip, time);
    animation::SampleClipTranslations(*clip, time, n, &out.translations);
    animation::SampleClipScales(*clip, time, n, &out.scales);
  }
  if (options.float_kernels) {
    // Each angle less its whole turns, in double, before float (which would round an angle of
    // thousands of degrees to 1e-4°).
    std::vector<Float4> angles;
    for (const Vec3& a : out.xzx) {
      angles.push_back(Float4{static_cast<float>(std::remainder(a.x(), 360.0)),
                              static_cast<float>(std::remainder(a.y(), 360.0)),
                              static_cast<float>(std::remainder(a.z(), 360.0)), 0});
    }
    kinematics::RotationBlocksF rotations;
    kinematics::EulerAnglesToRotationsF(angles, &rotations);
    ScaleRotations(rig->skeleton, out.scales, &rotations);
    RunFloat(rotations, float_rig, &out);
    return true;
  }
  kinematics::ForwardKinematics(rig->skeleton, FramePose(out), &out.transforms);
  out.tips = kinematics::TransformedTips(rig->skeleton, out.transforms);
  if (options.skin && rig->has_mesh()) {
    MatX3d positions, unused_normals;  // no weights: the mesh stays at rest
    out.dqs_fallbacks =
        skinning::SkinMesh(options.method, rig->mesh.vertices, MatX3d(), rig->weights,
                           out.transforms, &positions, &unused_normals);
    out.positions.push_back(std::move(positions));
  }
  return true;
}

namespace {

// *job (its clip or pose set) run on `rig` with `options` into a new frame; the inputs must be
// valid (asserted).
Frame RunValid(EvaluateFrameJob* job, const rig::Rig& rig, const FrameOptions& options,
               const FloatRig* float_rig) {
  Frame frame;
  job->rig = &rig;
  job->options = options;
  job->float_rig = float_rig;
  job->output = &frame;
  [[maybe_unused]] const bool ok = job->Run();
  assert(ok && "EvaluateFrame: invalid inputs");
  return frame;
}

}  // namespace

Frame EvaluateFrame(const rig::Rig& rig, const animation::Clip& clip, double t,
                    const FrameOptions& options, const FloatRig* float_rig) {
  EvaluateFrameJob job;
  job.clip = &clip;
  job.time = t;
  return RunValid(&job, rig, options, float_rig);
}

Frame EvaluateFrame(const rig::Rig& rig, const animation::Clip& clip,
                    const animation::CompiledClip& compiled, animation::ClipCursors* cursors,
                    double t, const FrameOptions& options, const FloatRig* float_rig) {
  assert(options.float_kernels && "the compiled clip is sampled by the float kernels only");
  EvaluateFrameJob job;
  job.clip = &clip;
  job.time = t;
  job.compiled_clip = &compiled;
  job.cursors = cursors;
  return RunValid(&job, rig, options, float_rig);
}

Frame EvaluatePose(const rig::Rig& rig, std::span<const Vec3> xzx, const PoseOffsets& offsets,
                   const FrameOptions& options, const FloatRig* float_rig) {
  EvaluateFrameJob job;
  job.pose = xzx;
  job.offsets = offsets;
  return RunValid(&job, rig, options, float_rig);
}

}  // namespace marionette::frame
