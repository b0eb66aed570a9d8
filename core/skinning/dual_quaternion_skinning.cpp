#include "core/skinning/dual_quaternion_skinning.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/skinning/dual_quaternion.h"

namespace marionette::skinning {
namespace {

// A blended real part shorter than this times Σ|w| is treated as zero: normalising it would
// amplify rounding by more than 1e6 (and a cancelled blend has no rotation at all).
constexpr double kMinRelativeRealNorm = 1e-6;

// Per-bone data computed once per call: the unit dual quaternion of each rigid T_i (identity for
// the others, which are never blended) and whether T_i is rigid.
struct BoneDualQuaternions {
  std::vector<DualQuaternion, Eigen::aligned_allocator<DualQuaternion>> q;
  std::vector<uint8_t> rigid;
};

BoneDualQuaternions ConvertBones(const AffineList& transforms) {
  BoneDualQuaternions bones;
  bones.q.reserve(transforms.size());
  bones.rigid.reserve(transforms.size());
  for (const Affine& t : transforms) {
    const bool rigid = IsRigid(t);
    bones.rigid.push_back(rigid ? 1 : 0);
    bones.q.push_back(rigid ? DualQuaternion::FromRigid(t) : DualQuaternion::Identity());
  }
  return bones;
}

// One vertex's influences: bones(v) and weights(v), equal lengths; weight 0 = unused entry.
struct Influences {
  std::span<const int32_t> bones;
  std::span<const double> weights;
  size_t bone_count = 0;  // #transforms

  size_t BoneAt(size_t k) const {
    assert(bones[k] >= 0 && static_cast<size_t>(bones[k]) < bone_count &&
           "a skin weight's bone has a transform");
    return static_cast<size_t>(bones[k]);
  }
};

enum class BlendOutcome { kNoInfluence, kBlended, kLinear };

// Σ_k w_k s_k q_k into *blend over the nonzero weights, each q_k flipped (s_k = −1) when its real
// part's dot product with the first influence's is negative. kLinear (LBS instead) when a bone
// is not rigid or the blended real part is (near) zero; kNoInfluence when no weight is nonzero.
BlendOutcome Blend(const Influences& in, const BoneDualQuaternions& bones, DualQuaternion* blend) {
  *blend = DualQuaternion::Zero();
  const DualQuaternion* first = nullptr;
  double total_weight = 0.0;
  for (size_t k = 0; k < in.weights.size(); ++k) {
    const double w = in.weights[k];
    if (w == 0.0) continue;
    const size_t bone = in.BoneAt(k);
    if (bones.rigid[bone] == 0) return BlendOutcome::kLinear;
    const DualQuaternion& q = bones.q[bone];
    if (first == nullptr) first = &q;
    blend->AddScaled(q.RealDot(*first) < 0.0 ? -w : w, q);
    total_weight += std::abs(w);
  }
  if (first == nullptr) return BlendOutcome::kNoInfluence;
  const bool rotation = blend->RealNorm() > kMinRelativeRealNorm * total_weight;
  return rotation ? BlendOutcome::kBlended : BlendOutcome::kLinear;
}

// n / |n|, or 0 for a zero vector (as LinearBlendSkinning's renormalisation).
Vec3 UnitOrZero(const Vec3& n) {
  const double length2 = n.squaredNorm();
  return length2 > 0 ? Vec3(n * (1.0 / std::sqrt(length2))) : Vec3::Zero();
}

// LBS of one vertex (DESIGN §2): M = Σ_k w_k T_k, p' = M p̂, n' = M₃ₓ₃ n̂ renormalised.
void SkinLinear(const Influences& in, const AffineList& transforms, const Vec3& p, const Vec3& n,
                Vec3* out_p, Vec3* out_n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (size_t k = 0; k < in.weights.size(); ++k) {
    if (in.weights[k] != 0.0) m += in.weights[k] * transforms[in.BoneAt(k)].matrix();
  }
  *out_p = (m.col(3) + m.col(0) * p[0] + m.col(1) * p[1] + m.col(2) * p[2]).head<3>();
  *out_n = UnitOrZero((m.col(0) * n[0] + m.col(1) * n[1] + m.col(2) * n[2]).head<3>());
}

// Skins vertex p̂ (normal n̂) into *out_p, *out_n. Returns true when it fell back to LBS. The
// blend is applied without Normalized(): its Rotation() and Translation() are those of b / ‖b‖.
bool SkinVertex(const Influences& in, const AffineList& transforms,
                const BoneDualQuaternions& bones, const Vec3& p, const Vec3& n, Vec3* out_p,
                Vec3* out_n) {
  DualQuaternion blend;
  switch (Blend(in, bones, &blend)) {
    case BlendOutcome::kNoInfluence:  // rest position and normal
      *out_p = p;
      *out_n = n;
      return false;
    case BlendOutcome::kLinear:
      SkinLinear(in, transforms, p, n, out_p, out_n);
      return true;
    case BlendOutcome::kBlended:
      break;
  }
  const Mat3 r = blend.Rotation();
  *out_p = r * p + blend.Translation();
  *out_n = UnitOrZero(r * n);
  return false;
}

}  // namespace

int DualQuaternionSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                           const rig::SkinWeights& weights, const AffineList& transforms,
                           MatX3d* positions, MatX3d* normals) {
  const Eigen::Index n = rest_positions.rows();
  const bool with_normals = rest_normals.rows() > 0;
  assert(!with_normals || rest_normals.rows() == n);
  if (weights.empty()) {
    *positions = rest_positions;
    if (with_normals) *normals = rest_normals;
    return 0;
  }
  assert(weights.vertex_count() == n && "one weight row per vertex");
  positions->resize(n, 3);
  if (with_normals) normals->resize(n, 3);
  const BoneDualQuaternions bones = ConvertBones(transforms);
  int fallbacks = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const int vertex = static_cast<int>(v);
    const Influences in{weights.bones(vertex), weights.weights(vertex), transforms.size()};
    assert(in.bones.size() == in.weights.size());
    const Vec3 rest_n = with_normals ? Vec3(rest_normals.row(v)) : Vec3::Zero();
    Vec3 p, normal;
    if (SkinVertex(in, transforms, bones, Vec3(rest_positions.row(v)), rest_n, &p, &normal)) {
      ++fallbacks;
    }
    positions->row(v) = p.transpose();
    if (with_normals) normals->row(v) = normal.transpose();
  }
  return fallbacks;
}

}  // namespace marionette::skinning
