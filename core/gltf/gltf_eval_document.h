// `marionette eval` on a glTF scene (DESIGN §5): which nodes count as bones and meshes, and the
// samples, by the specification's evaluation (gltf_evaluation.h).
#pragma once

#include <string>
#include <vector>

#include "core/io/eval_json_writer.h"
#include "core/io/gltf_scene.h"

namespace marionette::gltf {

// The nodes that are joints of some skin, ascending by node index.
std::vector<int> JointNodes(const io::GltfScene& scene);

// The eval document of `scene`:
// - bones: JointNodes, each with the index (in that list) of its nearest ancestor that is also a
//   joint as parent (−1 for none);
// - meshes: every node with a mesh, ascending by node index, then its primitives in order (name =
//   the mesh's name, node and primitive set);
// - one sample per time (the animation `animation` at t seconds; −1 = no animation), or a rest
//   sample (the nodes' own transforms) when `times` is empty: bone_transforms = global(joint) ·
//   inverseBindMatrix of the first skin (by index) listing the joint; tips = the joints' world
//   positions; positions = every stride-th vertex in world space (PrimitivePositions).
io::EvalDocument GltfEvalDocument(const io::GltfScene& scene, const std::string& input_name,
                                  int animation, const std::vector<double>& times, int stride,
                                  bool with_vertices);

}  // namespace marionette::gltf
