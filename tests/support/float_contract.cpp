#include "tests/support/float_contract.h"

#include <algorithm>
#include <random>
#include <vector>

#include "core/kinematics/forward_kinematics.h"
#include "core/skinning/dual_quaternion_skinning.h"
#include "core/skinning/dual_quaternion_skinning_f.h"
#include "core/skinning/linear_blend_skinning.h"
#include "core/skinning/linear_blend_skinning_f.h"
#include "core/skinning/packed_skin.h"

namespace marionette::testing {

double PositionErrorPerExtent(const MatX3d& rest, const MatX3d& reference, const MatX3f& actual) {
  if (reference.rows() == 0) return 0;
  const double extent = std::max(rest.cwiseAbs().maxCoeff(), reference.cwiseAbs().maxCoeff());
  return (actual.cast<double>() - reference).cwiseAbs().maxCoeff() / std::max(extent, 1e-300);
}

double TransformErrorPerExtent(const rig::Skeleton& s, const AffineList& reference,
                               const AffineList& actual) {
  double extent = 1, point_error = 0, linear_error = 0;
  for (int i = 0; i < s.size(); ++i) {
    const rig::Bone& bone = s.bone(i);
    const Affine &d = reference[static_cast<size_t>(i)], &f = actual[static_cast<size_t>(i)];
    for (const Vec3& rest :
         {Vec3(bone.rest_T.translation()), bone.rest_T * Vec3(bone.length, 0, 0)}) {
      extent = std::max({extent, rest.cwiseAbs().maxCoeff(), (d * rest).cwiseAbs().maxCoeff()});
      point_error = std::max(point_error, (f * rest - d * rest).cwiseAbs().maxCoeff());
    }
    const double magnitude = std::max(1.0, d.linear().cwiseAbs().maxCoeff());
    linear_error =
        std::max(linear_error, (f.linear() - d.linear()).cwiseAbs().maxCoeff() / magnitude);
  }
  return std::max(point_error / extent, linear_error);
}

double ScaledNormalError(const MatX3d& rest_normals, const rig::SkinWeights& weights,
                         const AffineList& transforms, const MatX3d& reference,
                         const MatX3f& actual) {
  double worst = 0;
  for (int v = 0; v < static_cast<int>(reference.rows()); ++v) {
    double length = 1;
    if (!weights.empty() && weights.influence_count(v) > 0) {
      Vec3 blended = Vec3::Zero();
      for (int k = 0; k < weights.influence_count(v); ++k) {
        const size_t bone = static_cast<size_t>(weights.bones(v)[static_cast<size_t>(k)]);
        blended += weights.weights(v)[static_cast<size_t>(k)] *
                   (transforms[bone].linear() * rest_normals.row(v).transpose());
      }
      length = blended.norm();
    }
    const double error = (actual.row(v).cast<double>() - reference.row(v)).cwiseAbs().maxCoeff();
    worst = std::max(worst, error * std::min(1.0, length));
  }
  return worst;
}

std::vector<Vec3> RandomInLimitAngles(const rig::Skeleton& s, std::mt19937* rng) {
  std::vector<Vec3> xzx(static_cast<size_t>(s.size()));
  for (int b = 0; b < s.size(); ++b) {
    for (int c = 0; c < 3; ++c) {
      double lo = s.bone(b).xzx_min[c], hi = s.bone(b).xzx_max[c];
      if (lo == 0 && hi == 0) lo = -180, hi = 180;
      xzx[static_cast<size_t>(b)][c] = std::uniform_real_distribution<double>(lo, hi)(*rng);
    }
  }
  return xzx;
}

namespace {

AffineList RandomTransforms(const rig::Skeleton& s, std::mt19937* rng) {
  const std::vector<Vec3> xzx = RandomInLimitAngles(s, rng);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Vec3 root = s.RestSize() * Vec3(unit(*rng), unit(*rng), unit(*rng));
  return kinematics::PosedTransforms(s, xzx, root);
}

}  // namespace

FloatSkinningErrors MeasureFloatSkinning(const rig::Rig& rig, int poses, std::uint32_t seed) {
  const skinning::PackedSkin skin =
      skinning::PackSkin(rig.mesh.vertices, rig.mesh.normals, rig.weights);
  std::mt19937 rng(seed);
  FloatSkinningErrors e;
  for (int k = 0; k < poses; ++k) {
    const AffineList transforms = RandomTransforms(rig.skeleton, &rng);
    AffineFList transforms_f;
    ToAffineF(transforms, &transforms_f);
    MatX3d p, n;
    MatX3f pf, nf;
    skinning::LinearBlendSkinning(rig.mesh.vertices, rig.mesh.normals, rig.weights, transforms, &p,
                                  &n);
    skinning::LinearBlendSkinningF(skin, transforms_f, &pf, &nf);
    e.lbs_position = std::max(e.lbs_position, PositionErrorPerExtent(rig.mesh.vertices, p, pf));
    e.lbs_normal =
        std::max(e.lbs_normal, ScaledNormalError(rig.mesh.normals, rig.weights, transforms, n, nf));
    e.dqs_fallbacks += skinning::DualQuaternionSkinning(rig.mesh.vertices, rig.mesh.normals,
                                                        rig.weights, transforms, &p, &n);
    e.dqs_fallbacks_f += skinning::DualQuaternionSkinningF(skin, transforms_f, &pf, &nf);
    e.dqs_position = std::max(e.dqs_position, PositionErrorPerExtent(rig.mesh.vertices, p, pf));
    // DQS normals are rotated, never shortened: no scaling (empty weights).
    e.dqs_normal = std::max(
        e.dqs_normal, ScaledNormalError(rig.mesh.normals, rig::SkinWeights{}, transforms, n, nf));
  }
  return e;
}

}  // namespace marionette::testing
