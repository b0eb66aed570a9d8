#include "app/render/bone_drawings.h"

#include <algorithm>

namespace marionette::render {

std::vector<BoneDrawing> BoneDrawings(const rig::Skeleton& skeleton, const AffineList& transforms,
                                      const std::vector<int>& selected, int active) {
  std::vector<BoneDrawing> bones;
  bones.reserve(static_cast<size_t>(skeleton.size()));
  for (int b = 0; b < skeleton.size(); ++b) {
    BoneDrawing drawing;
    drawing.frame = transforms[static_cast<size_t>(b)] * skeleton.bone(b).rest_T;
    drawing.length = skeleton.bone(b).length;
    const bool is_selected = std::find(selected.begin(), selected.end(), b) != selected.end();
    drawing.color = b == active ? kActiveBoneColor : is_selected ? kSelectedBoneColor : kBoneColor;
    bones.push_back(drawing);
  }
  return bones;
}

}  // namespace marionette::render
