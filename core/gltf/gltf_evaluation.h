// Evaluating a glTF 2.0 scene at a time, exactly as the specification says (DESIGN §2): node
// local transforms from the animation's channels (translation · rotation · scale), global
// transforms down the node forest, joint matrices = global(joint) · inverseBindMatrix, and
// skinned vertices v' = Σ w_i J_i v with the weights renormalised. The skinned mesh node's own
// transform is ignored. This path is independent of Marionette's rig model, so it also checks the
// import of glTF rigs into it.
#pragma once

#include "core/base/math_types.h"
#include "core/io/gltf_scene.h"

namespace marionette::gltf {

// Every node's local transform (parent node space) at time t seconds of animation `animation`
// (an index into scene.animations; −1: the nodes' own transforms). Channels that do not animate
// a node leave its own translation, rotation or scale.
AffineList LocalTransforms(const io::GltfScene& scene, int animation, double t);

// Every node's global transform (node space -> world space): parent's global · local.
AffineList GlobalTransforms(const io::GltfScene& scene, const AffineList& locals);

// The joint matrices of skin `skin`, one per joint: global(joint) · inverseBindMatrix (mesh space
// at bind -> world space).
AffineList JointMatrices(const io::GltfScene& scene, int skin, const AffineList& globals);

// World-space positions (#V by 3) of primitive `primitive` of the mesh on node `node`: skinned by
// the node's skin, or moved by the node's global transform when it has none. A vertex whose
// weights sum to 0 stays where its mesh-space position is.
MatX3d PrimitivePositions(const io::GltfScene& scene, int node, int primitive,
                          const AffineList& globals);

}  // namespace marionette::gltf
