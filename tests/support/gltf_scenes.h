// Small glTF scenes built in code for tests whose values are derived by hand.
#pragma once

#include <cstdint>
#include <vector>

#include "core/io/gltf_scene.h"

namespace marionette::testing {

// Node 0 (root joint at (1, 0, 0)) -> node 1 (joint, 2 up); node 2 holds the skinned mesh (skin
// 0 over joints 0 and 1, inverse binds from the bind pose) and is moved to x = 100, which skinning
// must ignore. Two vertices: (1, 3, 0) on joint 1, and (1, 1, 0) with weights 0.3 / 0.3 on joints
// 0 and 1. Animation 0 ("turn") turns the root 90° about +z between t = 0 and t = 1 (LINEAR).
io::GltfScene TwoJointScene();

// The texels of TexturedQuadScene's image, top row first: red, green / blue, white (RGBA).
extern const std::vector<uint8_t> kQuadTexels;

// One joint (node 0, at the origin) and a 2 m square in the z = 0 plane (node 1, skinned to it):
// corners (−1, −1), (1, −1), (1, 1), (−1, 1) with texture coordinates (0, 1), (1, 1), (1, 0),
// (0, 0), facing +z; material 0 ("checker") samples image 0, a 2 × 2 PNG of kQuadTexels, so the
// top-left quarter of the square (x < 0, y > 0) is red, the top-right green, the bottom-left blue
// and the bottom-right white.
io::GltfScene TexturedQuadScene();

}  // namespace marionette::testing
