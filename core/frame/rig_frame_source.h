// A Marionette rig and its clip as a FrameSource (EvaluateFrame at each time).
#pragma once

#include <span>
#include <vector>

#include "core/animation/track.h"
#include "core/frame/frame_source.h"
#include "core/rig/rig.h"

namespace marionette::frame {

class RigFrameSource final : public FrameSource {
 public:
  // `rig` and `clip` must outlive the source. `rest_pose` (#bones xzx, degrees), when given, is
  // the pose Rest() evaluates instead of all zeros (`eval --pose`).
  RigFrameSource(const rig::Rig& rig, const animation::Clip& clip,
                 std::vector<Vec3> rest_pose = {});

  std::vector<io::EvalBone> Bones() const override;
  // The rig's mesh, named after the rig (none without a mesh).
  std::vector<io::EvalMesh> Meshes() const override;
  Frame Rest(const FrameOptions& options) const override;
  Frame At(double t, const FrameOptions& options) const override;

 private:
  const rig::Rig& rig_;
  const animation::Clip& clip_;
  std::vector<Vec3> rest_pose_;
};

}  // namespace marionette::frame
