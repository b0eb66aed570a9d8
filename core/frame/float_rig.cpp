#include "core/frame/float_rig.h"

namespace marionette::frame {

FloatRig MakeFloatRig(const rig::Rig& rig, bool with_skin) {
  FloatRig out{kinematics::SkeletonF::From(rig.skeleton), {}};
  if (with_skin) out.skin = skinning::PackSkin(rig.mesh.vertices, MatX3d(0, 3), rig.weights);
  return out;
}

}  // namespace marionette::frame
