// A Marionette rig with its clip as a glTF 2.0 scene (export; io::WriteGltf writes it).
//
// Nodes: one per bone, in skeleton order, named as the bone, with the bone's parent; then, for a
// rig with a mesh, a last root node holding the mesh (and the skin when the rig has weights).
// A bone's node is its canonical frame turned to its scale axes Q (rig::Bone::scale_axes, the
// identity but for imported scaled bones): global(node) at rest = rest_T · Q, so its local
// transform is (rest_T(parent) · Q_parent)⁻¹ · rest_T · Q (translation and rotation, scale 1),
// and the skin's inverseBindMatrix is (rest_T · Q)⁻¹ (joint matrices are the identity at rest).
// A pose with local rotations R_i, translations d_i and scales s_i (kinematics::Pose) gives the
// local transform Q_pᵀ · L_i · [R_i · Q diag(s_i) Qᵀ | d_i] · Q: translation Q_pᵀ (t + A d_i),
// rotation Q_pᵀ · A · R_i · Q and scale s_i (L_i = [A | t] the rest local above); a root
// translation τ adds τ to every root's translation.
// Skin: joints = every bone node in skeleton order, skeleton = the first root, written even
// without a mesh (importers then still see a skeleton); JOINTS_0/1 and
// WEIGHTS_0/1 from the rig's weights (bone index = joint index), renormalised, unused slots
// joint 0 weight 0. A vertex without influences cannot be written (glTF weights sum to 1): it
// gets weight 1 on the first bone. Zero normals (vertices on no triangle) become +y.
// Animation: tracks whose keys glTF holds are written key for key, so the glTF evaluation equals
// Marionette's at any time: quaternion tracks of one interpolation (STEP, LINEAR, CUBICSPLINE;
// Catmull-Rom and Bézier keys sample as slerp, so LINEAR), and translation and scale tracks of
// one interpolation (STEP, LINEAR, CUBICSPLINE), with key times ≥ 0 (glTF's rule); the maps
// above are linear in the keys, tangents included. Other tracks are baked: Catmull-Rom on Euler
// angles is not a quaternion spline, so at every frame of the range (from frame max(0, start)
// to the end) the bone gets its rotation (LINEAR, slerp between frames, quaternions kept on one
// side so consecutive keys have a non-negative dot product), translation or scale key; a root
// under the clip's root translation gets a baked translation channel. At the frames the glTF
// evaluation of baked channels equals Marionette's up to float32 rounding. No tracks: no
// animation.
#pragma once

#include <optional>
#include <vector>

#include "core/animation/time_range.h"
#include "core/animation/track.h"
#include "core/io/gltf_scene.h"
#include "core/rig/rig.h"

namespace marionette::gltf {

// How the rotation tracks that glTF cannot hold key for key (twist-bend-twist angles, mixed
// interpolations) are baked: at every frame of the range (no tolerance), or from there with keys
// placed adaptively (animation::FitAdaptiveKeys, LINEAR slerp) so that every point the rig
// moves stays within `tolerance` (rest-space units) of Marionette's evaluation at any time: each
// bone's angle error (radians) times its reach (the farthest its tip, the vertices it weights and
// its descendants' points are from its joint at rest) is kept within tolerance / (the most bones
// on one root-to-leaf chain through it), checked at 8 times inside every segment.
struct BakeOptions {
  std::optional<double> tolerance;
  // When set, gets the keys a bake at every frame would write added to it (the keys written
  // key for key, and a key per frame for each channel baked).
  int* frame_keys = nullptr;
};

io::GltfScene RigGltfScene(const rig::Rig& rig, const animation::Clip& clip,
                           const animation::TimeRange& range, const BakeOptions& bake = {});

// Appends `clip` (baked over `range` where it must be) as one more animation of *scene, a scene
// RigGltfScene made for `rig`: how a document's other clips are exported. A clip without keys
// adds nothing.
void AddClipAnimation(const rig::Rig& rig, const animation::Clip& clip,
                      const animation::TimeRange& range, io::GltfScene* scene,
                      const BakeOptions& bake = {});

// The largest distance (rest-space units) between a bone's head or tip as `scene`'s animation
// `animation` places it (the glTF evaluation) and as Marionette's evaluation of `clip` does, at
// `times` (seconds).
double ExportedBoneError(const rig::Rig& rig, const animation::Clip& clip,
                         const io::GltfScene& scene, int animation,
                         const std::vector<double>& times);

}  // namespace marionette::gltf
