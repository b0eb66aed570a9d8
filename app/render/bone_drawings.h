// What the renderer draws for a posed skeleton: one octahedral bone per bone, coloured by state.
#pragma once

#include <vector>

#include "app/render/scene_renderer.h"
#include "core/rig/skeleton.h"

namespace marionette::render {

inline const Color kBoneColor{0.55F, 0.57F, 0.62F, 1.0F};
inline const Color kSelectedBoneColor{0.35F, 0.65F, 1.0F, 1.0F};
inline const Color kActiveBoneColor{1.0F, 0.62F, 0.2F, 1.0F};

// Bones of `skeleton` posed by `transforms` (#bones, rest -> posed space). `selected` bones are
// drawn in the selection colour, the `active` one (−1: none) in the active colour.
std::vector<BoneDrawing> BoneDrawings(const rig::Skeleton& skeleton, const AffineList& transforms,
                                      const std::vector<int>& selected, int active);

}  // namespace marionette::render
