// What the float kernels need of a rig, prepared once (`eval --precision float`): the skeleton's
// rest transforms in product form (forward_kinematics_f.h) and the mesh packed with its weights
// (packed_skin.h).
#pragma once

#include "core/kinematics/forward_kinematics_f.h"
#include "core/rig/rig.h"
#include "core/skinning/packed_skin.h"

namespace marionette::frame {

struct FloatRig {
  kinematics::SkeletonF skeleton;
  skinning::PackedSkin skin;  // no normals (frames carry positions only); empty without the skin
};

// `with_skin` false leaves the skin out, for frames that only pose the skeleton
// (FrameOptions::skin false: the motion trail, the ghosts).
FloatRig MakeFloatRig(const rig::Rig& rig, bool with_skin = true);

}  // namespace marionette::frame
