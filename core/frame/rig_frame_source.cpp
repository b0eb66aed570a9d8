#include "core/frame/rig_frame_source.h"

#include <utility>

#include "core/frame/evaluate_frame.h"
#include "core/frame/float_rig.h"

namespace marionette::frame {

RigFrameSource::RigFrameSource(const rig::Rig& rig, const animation::Clip& clip,
                               std::vector<Vec3> rest_pose)
    : rig_(rig), clip_(clip), rest_pose_(std::move(rest_pose)) {
  if (rest_pose_.empty()) rest_pose_.assign(static_cast<size_t>(rig.skeleton.size()), Vec3::Zero());
}

RigFrameSource::~RigFrameSource() = default;

std::vector<io::EvalBone> RigFrameSource::Bones() const {
  std::vector<io::EvalBone> bones;
  for (const rig::Bone& bone : rig_.skeleton.bones()) bones.push_back({bone.name, bone.parent});
  return bones;
}

std::vector<io::EvalMesh> RigFrameSource::Meshes() const {
  if (!rig_.has_mesh()) return {};
  return {{rig_.name, rig_.mesh.vertex_count(), -1, -1}};
}

const FloatRig* RigFrameSource::PreparedFloatRig(const FrameOptions& options) const {
  if (!options.float_kernels) return nullptr;
  // Packed with the skin only when the first call skins (`eval --no-vertices` never does).
  std::call_once(float_once_, [this, &options] {
    float_rig_ = std::make_unique<FloatRig>(MakeFloatRig(rig_, options.skin));
    compiled_clip_ = std::make_unique<animation::CompiledClip>(clip_, rig_.skeleton.size());
  });
  // A later call that skins a rig prepared without its skin: the job prepares its own.
  if (options.skin && float_rig_->skin.vertex_count != rig_.mesh.vertex_count()) return nullptr;
  return float_rig_.get();
}

Frame RigFrameSource::Rest(const FrameOptions& options) const {
  return EvaluatePose(rig_, rest_pose_, {}, options, PreparedFloatRig(options));
}

Frame RigFrameSource::At(double t, const FrameOptions& options) const {
  if (!options.float_kernels) return EvaluateFrame(rig_, clip_, t, options);
  const FloatRig* prepared = PreparedFloatRig(options);  // null: the job prepares its own
  // Each thread samples its own run of times in order (eval splits by sample): cursors per
  // thread (a cursor left by another source only costs a search).
  thread_local animation::ClipCursors cursors;
  return EvaluateFrame(rig_, clip_, *compiled_clip_, &cursors, t, options, prepared);
}

}  // namespace marionette::frame
