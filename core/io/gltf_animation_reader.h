// Reads the animations of a glTF model (glTF 2.0 §3.11): per channel the target node and path,
// the interpolation, the key times and the values. Part of the glTF reader (gltf_reader.h);
// tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// Every animation of `model`, in file order; "weights" (morph target) channels are left out.
// Checks, with errors naming `file` and the place (`animations[0] ("Walk").channels[2]`,
// `animations[0] ("Walk").samplers[1].input: accessors[5]`):
// - the channel's sampler and target node exist; the path is translation, rotation, scale or
//   weights; the node has no matrix; no two channels of an animation share a node and path;
// - interpolation is STEP, LINEAR or CUBICSPLINE;
// - input: SCALAR FLOAT, finite, ≥ 0 and strictly increasing;
// - output: VEC3 FLOAT (translation, scale) or VEC4 FLOAT or normalized integers (rotation,
//   converted to floats), finite, one element per key (three for CUBICSPLINE).
Result<std::vector<GltfAnimation>> ReadGltfAnimations(const tinygltf::Model& model,
                                                      std::string_view file);

}  // namespace marionette::io
