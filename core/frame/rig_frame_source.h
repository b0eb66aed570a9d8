// A Marionette rig and its clip as a FrameSource (EvaluateFrame at each time).
#pragma once

#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "core/animation/track.h"
#include "core/frame/frame_source.h"
#include "core/rig/rig.h"

namespace marionette::animation {
class CompiledClip;
}  // namespace marionette::animation

namespace marionette::frame {

struct FloatRig;

class RigFrameSource final : public FrameSource {
 public:
  // `rig` and `clip` must outlive the source. `rest_pose` (#bones xzx, degrees), when given, is
  // the pose Rest() evaluates instead of all zeros (`eval --pose`).
  RigFrameSource(const rig::Rig& rig, const animation::Clip& clip,
                 std::vector<Vec3> rest_pose = {});
  ~RigFrameSource() override;

  std::vector<io::EvalBone> Bones() const override;
  // The rig's mesh, named after the rig (none without a mesh).
  std::vector<io::EvalMesh> Meshes() const override;
  Frame Rest(const FrameOptions& options) const override;
  Frame At(double t, const FrameOptions& options) const override;

 private:
  // The rig prepared for the float kernels, and the clip compiled for them, made at the first
  // call that asks for them (once, whichever thread gets there first).
  const FloatRig* PreparedFloatRig(const FrameOptions& options) const;

  const rig::Rig& rig_;
  const animation::Clip& clip_;
  std::vector<Vec3> rest_pose_;
  mutable std::once_flag float_once_;
  mutable std::unique_ptr<FloatRig> float_rig_;
  mutable std::unique_ptr<animation::CompiledClip> compiled_clip_;
};

}  // namespace marionette::frame
