#include "core/frame/float_rig.h"

namespace marionette::frame {

FloatRig MakeFloatRig(const rig::Rig& rig) {
  return FloatRig{kinematics::SkeletonF::From(rig.skeleton),
                  skinning::PackSkin(rig.mesh.vertices, MatX3d(0, 3), rig.weights)};
}

}  // namespace marionette::frame
