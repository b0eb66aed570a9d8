#include "core/skinning/skin_mesh.h"

#include <string>

#include "core/skinning/dual_quaternion_skinning.h"
#include "core/skinning/linear_blend_skinning.h"

namespace marionette::skinning {

int SkinMesh(SkinningMethod method, const MatX3d& rest_positions, const MatX3d& rest_normals,
             const rig::SkinWeights& weights, const AffineList& transforms, MatX3d* positions,
             MatX3d* normals) {
  if (method == SkinningMethod::kDualQuaternion) {
    return DualQuaternionSkinning(rest_positions, rest_normals, weights, transforms, positions,
                                  normals);
  }
  LinearBlendSkinning(rest_positions, rest_normals, weights, transforms, positions, normals);
  return 0;
}

std::string DqsFallbackWarning(std::string_view rig, int fallbacks) {
  return std::string(rig) + ": " + std::to_string(fallbacks) +
         " vertices follow a bone with scale or shear; dual-quaternion skinning skins them by LBS";
}

}  // namespace marionette::skinning
