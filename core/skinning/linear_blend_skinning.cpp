#include "core/skinning/linear_blend_skinning.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace marionette::skinning {
namespace {

// Vertices per block: normals are renormalised a block at a time so sqrt and division (the
// slowest instructions here) run as full-width vector instructions instead of once per vertex.
constexpr int kBlock = 16;

// Skins vertices [0, count) of a block with a compile-time slot count, so the slot loop unrolls.
// The bone matrices are blended as Affine3d's 4x4 column-major storage (two 512-bit or four
// 256-bit FMAs per influence); the blended columns then transform position and normal with
// broadcast FMAs. Writes posed positions, unnormalised normals and their squared lengths.
template <int kSlots>
void SkinBlock(const AffineList& bones, const int32_t* ids, const double* w, const double* p,
               const double* rn, int count, double* out_p, double* out_n, double* length2) {
  for (int v = 0; v < count; ++v, ids += kSlots, w += kSlots, p += 3, out_p += 3) {
    double total = w[0];
    Eigen::Matrix4d m = w[0] * bones[static_cast<size_t>(ids[0])].matrix();
    for (int k = 1; k < kSlots; ++k) {
      total += w[k];
      m += w[k] * bones[static_cast<size_t>(ids[k])].matrix();
    }
    if (total == 0.0) m.setIdentity();  // no influence: keep the rest position and normal
    const Eigen::Vector4d pos = m.col(3) + m.col(0) * p[0] + m.col(1) * p[1] + m.col(2) * p[2];
    out_p[0] = pos[0];
    out_p[1] = pos[1];
    out_p[2] = pos[2];
    if (rn == nullptr) continue;
    const Eigen::Vector4d nrm = m.col(0) * rn[0] + m.col(1) * rn[1] + m.col(2) * rn[2];
    out_n[0] = nrm[0];
    out_n[1] = nrm[1];
    out_n[2] = nrm[2];
    length2[v] = nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2];
    rn += 3;
    out_n += 3;
  }
}

// Divides the block's normals (count by 3) by their lengths; zero normals stay zero. Eigen's
// 4-wide packet sqrt and division are exact IEEE operations (its 8-wide sqrt is a fast-math
// approximation, and std::sqrt stays scalar because of errno).
void NormaliseBlock(const double* length2, int count, double* normals) {
  alignas(32) double inv[kBlock];
  for (int v = 0; v < kBlock; v += 4) {
    Eigen::Map<Eigen::Array4d, Eigen::Aligned32>(inv + v) =
        Eigen::Map<const Eigen::Array4d, Eigen::Aligned32>(length2 + v).sqrt().inverse();
  }
  for (int v = 0; v < kBlock; ++v) inv[v] = length2[v] > 0 ? inv[v] : 0.0;
  for (int v = 0; v < count; ++v) {
    for (int c = 0; c < 3; ++c) normals[3 * v + c] *= inv[v];
  }
}

template <int kSlots>
void SkinAll(const AffineList& bones, const rig::SkinWeights& weights, const MatX3d& rest_p,
             const MatX3d& rest_n, MatX3d* positions, MatX3d* normals) {
  const bool with_normals = rest_n.rows() > 0;
  const int n = static_cast<int>(rest_p.rows());
  for (int begin = 0; begin < n; begin += kBlock) {
    const int count = std::min(kBlock, n - begin);
    const size_t slot = static_cast<size_t>(begin) * kSlots;
    alignas(32) double length2[kBlock] = {};
    SkinBlock<kSlots>(bones, weights.all_bones().data() + slot,
                      weights.all_weights().data() + slot, rest_p.data() + 3 * begin,
                      with_normals ? rest_n.data() + 3 * begin : nullptr, count,
                      positions->data() + 3 * begin,
                      with_normals ? normals->data() + 3 * begin : nullptr, length2);
    if (with_normals) NormaliseBlock(length2, count, normals->data() + 3 * begin);
  }
}

using SkinFunction = void (*)(const AffineList&, const rig::SkinWeights&, const MatX3d&,
                              const MatX3d&, MatX3d*, MatX3d*);
constexpr SkinFunction kSkinBySlots[rig::kMaxInfluences + 1] = {
    nullptr,     &SkinAll<1>, &SkinAll<2>, &SkinAll<3>, &SkinAll<4>,
    &SkinAll<5>, &SkinAll<6>, &SkinAll<7>, &SkinAll<8>};

}  // namespace

void LinearBlendSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                         const rig::SkinWeights& weights, const AffineList& transforms,
                         MatX3d* positions, MatX3d* normals) {
  const Eigen::Index n = rest_positions.rows();
  assert(weights.vertex_count() == n && "one weight row per vertex");
  const bool with_normals = rest_normals.rows() > 0;
  assert(!with_normals || rest_normals.rows() == n);
  positions->resize(n, 3);
  if (with_normals) normals->resize(n, 3);
  if (n == 0) return;
  const int slots = weights.influences_per_vertex();
  assert(slots >= 1 && slots <= rig::kMaxInfluences);
  kSkinBySlots[slots](transforms, weights, rest_positions, rest_normals, positions, normals);
}

}  // namespace marionette::skinning
