#include "core/skinning/dual_quaternion_skinning_f.h"

#include <atomic>
#include <cassert>
#include <cmath>
#include <vector>

#include "core/base/parallel_for.h"
#include "core/skinning/dual_quaternion.h"
#include "core/skinning/linear_blend_skinning.h"
#include "core/skinning/skin_block_f.h"

namespace marionette::skinning {
namespace {

constexpr float kMinRelativeRealNorm = 1e-6f;  // as the double kernel

// Per bone: its unit dual quaternion (real x y z w, dual x y z w; identity when not rigid) and
// whether it is rigid.
struct BoneQuaternions {
  std::vector<Float8> q;
  std::vector<bool> rigid;
};

BoneQuaternions ConvertBones(std::span<const AffineF> transforms) {
  BoneQuaternions bones;
  bones.q.reserve(transforms.size());
  for (const AffineF& f : transforms) {
    const Affine t = f.ToAffine();
    const bool rigid = IsRigid(t, kRigidToleranceF);
    const DualQuaternion d = rigid ? DualQuaternion::FromRigid(t) : DualQuaternion::Identity();
    Float8 q;
    for (int i = 0; i < 4; ++i) {
      q[i] = static_cast<float>(d.real.coeffs()[i]);
      q[4 + i] = static_cast<float>(d.dual.coeffs()[i]);
    }
    bones.q.push_back(q);
    bones.rigid.push_back(rigid);
  }
  return bones;
}

// One vertex's blend: Σ_k ±w_k q_k over its slots (padding has weight 0), signs against the
// first influence. False when a weighted bone is not rigid (then LBS).
bool Blend(const BoneQuaternions& bones, const int32_t* ids, const float* w, int slots,
           Float8* blend, float* total_weight) {
  Float8 b{};
  float total = 0;
  const Float8* first = nullptr;
  for (int k = 0; k < slots; ++k) {
    if (w[k] == 0) continue;
    const size_t bone = static_cast<size_t>(ids[k]);
    if (!bones.rigid[bone]) return false;
    const Float8& q = bones.q[bone];
    if (first == nullptr) first = &q;
    const float dot =
        q[0] * (*first)[0] + q[1] * (*first)[1] + q[2] * (*first)[2] + q[3] * (*first)[3];
    b += (dot < 0 ? -w[k] : w[k]) * q;
    total += std::abs(w[k]);
  }
  *blend = b;
  *total_weight = total;
  return true;
}

// A block's blends by component (8 lanes each), turned into the matrices of b / ‖b‖ as
// DualQuaternion::Rotation() and Translation() do: R in m[j][i] = R(i, j), t in m[3].
struct BlockBlends {
  Float8 x{}, y{}, z{}, w{}, dx{}, dy{}, dz{}, dw{};

  void Set(int l, const Float8& b) {
    x[l] = b[0];
    y[l] = b[1];
    z[l] = b[2];
    w[l] = b[3];
    dx[l] = b[4];
    dy[l] = b[5];
    dz[l] = b[6];
    dw[l] = b[7];
  }
  BlockMatrices Matrices() const {
    const Float8 norm2 = x * x + y * y + z * z + w * w;
    const Float8 s = 2.0f / (norm2 > 0 ? norm2 : Float8{} + 1.0f);
    BlockMatrices r;
    r.m[0][0] = 1 - s * (y * y + z * z);
    r.m[1][0] = s * (x * y - w * z);
    r.m[2][0] = s * (x * z + w * y);
    r.m[0][1] = s * (x * y + w * z);
    r.m[1][1] = 1 - s * (x * x + z * z);
    r.m[2][1] = s * (y * z - w * x);
    r.m[0][2] = s * (x * z - w * y);
    r.m[1][2] = s * (y * z + w * x);
    r.m[2][2] = 1 - s * (x * x + y * y);
    r.m[3][0] = s * (w * dx - dw * x + (y * dz - z * dy));  // vec(2 d r*) / |r|²
    r.m[3][1] = s * (w * dy - dw * y + (z * dx - x * dz));
    r.m[3][2] = s * (w * dz - dw * z + (x * dy - y * dx));
    return r;
  }
};

// The LBS blend Σ_k w_k T_k of one vertex (the fallback), as LinearBlendSkinningF's.
void LinearBlend(std::span<const AffineF> transforms, const int32_t* ids, const float* w, int slots,
                 Float8* lo, Float8* hi) {
  *lo = Float8{};
  *hi = Float8{};
  for (int k = 0; k < slots; ++k) {
    *lo += w[k] * transforms[static_cast<size_t>(ids[k])].lo;
    *hi += w[k] * transforms[static_cast<size_t>(ids[k])].hi;
  }
}

// Skins one block; returns its LBS fallbacks. Every lane's blend becomes a matrix (the DQS
// rotation and translation, or for a fallback the LBS blend), then positions and normals are
// transformed 8 lanes at a time.
int SkinBlock(const PackedSkin& skin, std::span<const AffineF> transforms,
              const BoneQuaternions& bones, int block, float* out_p, float* out_n) {
  const BlockView b = ViewOf(skin, block);
  constexpr Float8 kIdentity = {0, 0, 0, 1, 0, 0, 0, 0};  // also the rest of vertices without
  BlockBlends blends;                                     // influence and of unused lanes
  bool linear[kSkinBlock] = {};
  int fallbacks = 0;
  for (int l = 0; l < kSkinBlock; ++l) {
    Float8 q = kIdentity;
    float total = 0;
    const bool blended = l < b.count && skin.rest_weight[static_cast<size_t>(b.begin + l)] == 0;
    if (blended &&
        (!Blend(bones, b.bones + l * b.slots, b.weights + l * b.slots, b.slots, &q, &total) ||
         std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) <=
             kMinRelativeRealNorm * total)) {
      linear[l] = true;
      ++fallbacks;
      q = kIdentity;
    }
    blends.Set(l, q);
  }
  BlockMatrices m = blends.Matrices();
  for (int l = 0; l < b.count; ++l) {
    if (!linear[l]) continue;
    Float8 lo, hi;
    LinearBlend(transforms, b.bones + l * b.slots, b.weights + l * b.slots, b.slots, &lo, &hi);
    m.SetLane(l, lo, hi);
  }
  StoreRows(m.Apply(LoadBlock(skin.positions, block), true), b.count, out_p + 3 * b.begin);
  if (out_n != nullptr) {
    StoreRows(Unit(m.Apply(LoadBlock(skin.normals, block), false)), b.count, out_n + 3 * b.begin);
  }
  return fallbacks;
}

}  // namespace

int DualQuaternionSkinningF(const PackedSkin& skin, std::span<const AffineF> transforms,
                            MatX3f* positions, MatX3f* normals) {
  assert(static_cast<int>(transforms.size()) >= skin.bone_count);
  positions->resize(skin.vertex_count, 3);
  float* out_n = nullptr;
  if (skin.has_normals() && normals != nullptr) {
    normals->resize(skin.vertex_count, 3);
    out_n = normals->data();
  }
  const BoneQuaternions bones = ConvertBones(transforms);
  std::atomic<int> fallbacks{0};
  const int grain = skin.vertex_count > kParallelSkinningVertices ? 512 : skin.block_count();
  ParallelFor(skin.block_count(), grain, [&](int first, int last) {
    int found = 0;
    for (int block = first; block < last; ++block) {
      found += SkinBlock(skin, transforms, bones, block, positions->data(), out_n);
    }
    fallbacks += found;
  });
  return fallbacks.load();
}

}  // namespace marionette::skinning
