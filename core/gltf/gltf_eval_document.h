// `marionette eval` on a glTF scene (DESIGN §5): the eval document of a GltfFrameSource.
#pragma once

#include <string>
#include <vector>

#include "core/io/eval_json_writer.h"
#include "core/io/gltf_scene.h"

namespace marionette::gltf {

// The eval document of `scene` (gltf_frame_source.h says which nodes are bones and meshes): one
// sample per time (the animation `animation` at t seconds; −1 = no animation), or a rest sample
// (the nodes' own transforms) when `times` is empty; every stride-th vertex when with_vertices;
// `skin` −1 for every skin's joints and every mesh, else that skin's joints and meshes.
io::EvalDocument GltfEvalDocument(const io::GltfScene& scene, const std::string& input_name,
                                  int animation, const std::vector<double>& times, int stride,
                                  bool with_vertices, int skin = -1);

}  // namespace marionette::gltf
