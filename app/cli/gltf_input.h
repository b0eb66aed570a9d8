// glTF inputs of the verbs (DESIGN §5): `eval` and `info` on .gltf and .glb files, through the
// specification's evaluation (core/gltf/).
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::cli {

// The animation `clip` names in `scene`: "" = the first (−1 when there is none), a whole number
// = that index, otherwise the animation of that name (io::ChooseByIndexOrName). Errors name
// `file` and list the clips.
Result<int> ResolveClip(const io::GltfScene& scene, const std::string& clip,
                        const std::string& file);

// What `marionette info` prints for a glTF scene.
std::string DescribeGltf(const io::GltfScene& scene, const std::string& file);

}  // namespace marionette::cli
