// Small glTF scenes built in code for tests whose values are derived by hand.
#pragma once

#include "core/io/gltf_scene.h"

namespace marionette::testing {

// Node 0 (root joint at (1, 0, 0)) -> node 1 (joint, 2 up); node 2 holds the skinned mesh (skin
// 0 over joints 0 and 1, inverse binds from the bind pose) and is moved to x = 100, which skinning
// must ignore. Two vertices: (1, 3, 0) on joint 1, and (1, 1, 0) with weights 0.3 / 0.3 on joints
// 0 and 1. Animation 0 ("turn") turns the root 90° about +z between t = 0 and t = 1 (LINEAR).
io::GltfScene TwoJointScene();

}  // namespace marionette::testing
