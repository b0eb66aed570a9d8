#include "core/kinematics/forward_kinematics_f.h"

#include <cassert>
#include <cstring>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace marionette::kinematics {
namespace {

constexpr int kLanes = 8;

// a · b of 8 pairs of 3x3 matrices, lane by lane.
Matrix3Block Product(const Matrix3Block& a, const Matrix3Block& b) {
  Matrix3Block p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      p.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    }
  }
  return p;
}

// The locals of one block: local[k][j][lane] = L(k, j) of its bone, column 3 the translation
// t − M t with M = A R A⁻¹.
void Locals(const RestBlock& rest, const Matrix3Block& rotations, Float8 local[3][4]) {
  const Matrix3Block m = Product(Product(rest.a, rotations), rest.a_inverse);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 3; ++j) local[k][j] = m.m[k][j];
    local[k][3] =
        rest.t[k] - (m.m[k][0] * rest.t[0] + m.m[k][1] * rest.t[1] + m.m[k][2] * rest.t[2]);
  }
}

Float4 Load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

void Store4(const Float4& v, float* p) { std::memcpy(p, &v, sizeof v); }

// *p in every lane, read by one broadcast load where the target has it (a broadcast from a
// register is a shuffle, which would make the chain product shuffle-bound).
Float4 Broadcast(const float* p) {
#if defined(__AVX__)
  return reinterpret_cast<Float4>(_mm_broadcast_ss(p));
#else
  return Float4{*p, *p, *p, *p};
#endif
}

// out = parent · L, L = lane `lane` of `local`; parent and out as AffineF (column j at float
// 4 j).
void ChainProduct(const AffineF& parent, const Float8 local[3][4], int lane, AffineF* out) {
  const float* p = reinterpret_cast<const float*>(&parent);
  const Float4 c0 = Load4(p), c1 = Load4(p + 4), c2 = Load4(p + 8), t = Load4(p + 12);
  float* o = reinterpret_cast<float*>(out);
  const float* l = reinterpret_cast<const float*>(local) + lane;  // L(k, j) at l[8 (4 k + j)]
  for (int j = 0; j < 4; ++j) {
    Float4 column = c0 * Broadcast(l + 8 * j) + c1 * Broadcast(l + 8 * (4 + j)) +
                    c2 * Broadcast(l + 8 * (8 + j));
    if (j == 3) column += t;
    Store4(column, o + 4 * j);
  }
}

// L itself, shifted by `shift` (a root).
AffineF RootTransform(const Float8 local[3][4], int lane, const Vec3& shift) {
  AffineF out = AffineF::Identity();
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 3; ++k) {
      const float s = j == 3 ? static_cast<float>(shift[k]) : 0.0f;
      (j < 2 ? out.lo : out.hi)[4 * (j % 2) + k] = local[k][j][lane] + s;
    }
  }
  return out;
}

void SetLane(const Eigen::Matrix3d& m, int lane, Matrix3Block* block) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) block->m[i][j][lane] = static_cast<float>(m(i, j));
  }
}

Matrix3Block IdentityBlock() {
  Matrix3Block b{};
  for (int i = 0; i < 3; ++i) b.m[i][i] = Float8{1, 1, 1, 1, 1, 1, 1, 1};
  return b;
}

}  // namespace

SkeletonF SkeletonF::From(const rig::Skeleton& skeleton) {
  SkeletonF s;
  const int n = skeleton.size();
  s.rest.assign(static_cast<size_t>((n + kLanes - 1) / kLanes),
                RestBlock{IdentityBlock(), IdentityBlock(), {}});
  for (int i = 0; i < n; ++i) {
    s.parents.push_back(skeleton.bone(i).parent);
    RestBlock& block = s.rest[static_cast<size_t>(i / kLanes)];
    const Affine& rest = skeleton.bone(i).rest_T;
    SetLane(rest.linear(), i % kLanes, &block.a);
    SetLane(skeleton.rest_inverse(i).linear(), i % kLanes, &block.a_inverse);
    for (int k = 0; k < 3; ++k) block.t[k][i % kLanes] = static_cast<float>(rest.translation()[k]);
  }
  return s;
}

namespace {

// Adds A_i · d_i (the rest frame times the bone's translation) to the locals' translations of
// block b's bones.
void AddTranslations(const RestBlock& rest, std::span<const Vec3> translations, int b, int n,
                     Float8 local[3][4]) {
  for (int i = b * kLanes; i < std::min(n, (b + 1) * kLanes); ++i) {
    const int lane = i - b * kLanes;
    const Vec3& d = translations[static_cast<size_t>(i)];
    for (int k = 0; k < 3; ++k) {
      local[k][3][lane] += static_cast<float>(
          rest.a.m[k][0][lane] * d[0] + rest.a.m[k][1][lane] * d[1] + rest.a.m[k][2][lane] * d[2]);
    }
  }
}

}  // namespace

void ForwardKinematicsF(const SkeletonF& skeleton, std::span<const Matrix3Block> rotations,
                        const Vec3& root_translation, AffineFList* transforms,
                        std::span<const Vec3> translations) {
  assert(rotations.size() == skeleton.rest.size() && "one rotation block per 8 bones");
  const int n = skeleton.size();
  transforms->resize(static_cast<size_t>(n));
  AffineF* t = transforms->data();
  alignas(32) Float8 local[3][4];
  for (int b = 0; b * kLanes < n; ++b) {
    Locals(skeleton.rest[static_cast<size_t>(b)], rotations[static_cast<size_t>(b)], local);
    if (!translations.empty()) {
      AddTranslations(skeleton.rest[static_cast<size_t>(b)], translations, b, n, local);
    }
    const int end = std::min(n, (b + 1) * kLanes);
    for (int i = b * kLanes; i < end; ++i) {
      const int parent = skeleton.parents[static_cast<size_t>(i)];
      if (parent >= 0) {
        ChainProduct(t[parent], local, i - b * kLanes, &t[i]);
      } else {
        t[i] = RootTransform(local, i - b * kLanes, root_translation);
      }
    }
  }
}

void RotationsF(const Pose& pose, RotationBlocksF* rotations) {
  const int n = static_cast<int>(pose.rotations.size());
  rotations->assign(static_cast<size_t>((n + kLanes - 1) / kLanes), IdentityBlock());
  for (int i = 0; i < n; ++i) SetRotationF(i, pose.rotations[static_cast<size_t>(i)], rotations);
}

void SetRotationF(int bone, const Mat3& r, RotationBlocksF* rotations) {
  SetLane(r, bone % kLanes, &(*rotations)[static_cast<size_t>(bone / kLanes)]);
}

void ScaleRotationF(int bone, const Mat3& k, RotationBlocksF* rotations) {
  const Matrix3Block& block = (*rotations)[static_cast<size_t>(bone / kLanes)];
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = block.m[i][j][bone % kLanes];
  }
  SetRotationF(bone, r * k, rotations);
}

}  // namespace marionette::kinematics
