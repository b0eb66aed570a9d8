#include "core/skinning/rigid_skinning.h"

#include <cassert>

namespace marionette::skinning {

void RigidSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                   const rig::SkinWeights& weights, const AffineList& transforms, MatX3d* positions,
                   MatX3d* normals) {
  const Eigen::Index n = rest_positions.rows();
  const bool with_normals = rest_normals.rows() > 0;
  if (weights.empty()) {
    *positions = rest_positions;
    if (with_normals) *normals = rest_normals;
    return;
  }
  assert(weights.vertex_count() == n && "one weight row per vertex");
  positions->resize(n, 3);
  if (with_normals) normals->resize(n, 3);
  for (Eigen::Index v = 0; v < n; ++v) {
    const int bone = weights.HeaviestBone(static_cast<int>(v));
    const Affine t = bone < 0 ? Affine::Identity() : transforms[static_cast<size_t>(bone)];
    positions->row(v) = (t * Vec3(rest_positions.row(v))).transpose();
    if (with_normals) {
      normals->row(v) = (t.linear() * Vec3(rest_normals.row(v))).normalized().transpose();
    }
  }
}

}  // namespace marionette::skinning
