#include "core/skinning/linear_blend_skinning.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/base/parallel_for.h"

namespace marionette::skinning {
namespace {

// Vertices per block. Normals are renormalised a block at a time: sqrt and division are the
// slowest instructions here, and batched they run 4 lanes wide and overlap with the next block's
// blending instead of stalling every vertex (bench/skinning_bench.cpp, docs/PERFORMANCE.md).
constexpr int kBlock = 64;

// Σ_k w[k] T_ids[k] over `count` influences (the identity for none: the rest pose). With
// Slots > 0 the count is Slots, known at compile time, so the loop unrolls into straight-line
// vector code.
template <int Slots>
Eigen::Matrix4d Blend(const AffineList& bones, const int32_t* ids, const double* w, int count) {
  const int n = Slots > 0 ? Slots : count;
  if (Slots == 0 && n == 0) return Eigen::Matrix4d::Identity();
  Eigen::Matrix4d m = w[0] * bones[static_cast<size_t>(ids[0])].matrix();
  for (int k = 1; k < n; ++k) m += w[k] * bones[static_cast<size_t>(ids[k])].matrix();
  return m;
}

// Skins `count` vertices starting at vertex `first`: M = Σ_k w_k T_k over the vertex's
// influences (every stored weight, as written), blended on Affine3d's own 4x4 column-major
// storage (no repacking; two 512-bit or four 256-bit FMAs per influence), then the columns of M
// transform the position and normal with broadcast FMAs. Slots > 0: every vertex has exactly
// Slots influences (SkinWeights::uniform_influences), so no offsets are read; 0: any count.
// Inputs: p, rn: count by 3 (rest space; rn null for no normals).
// Outputs: out_p count by 3 (posed space); normals[0, count) unnormalised (with rn only).
template <int Slots>
void SkinBlock(const AffineList& bones, const rig::SkinWeights& weights, int first, const double* p,
               const double* rn, int count, double* out_p, Eigen::Vector4d* normals) {
  const int32_t* offsets = weights.offsets().data() + first;
  const int32_t* ids = weights.all_bones().data();
  const double* w = weights.all_weights().data();
  for (int v = 0; v < count; ++v, p += 3, out_p += 3) {
    const int32_t begin = Slots > 0 ? (first + v) * Slots : offsets[v];
    const Eigen::Matrix4d m =
        Blend<Slots>(bones, ids + begin, w + begin, Slots > 0 ? Slots : offsets[v + 1] - begin);
    const Eigen::Vector4d pos = m.col(3) + m.col(0) * p[0] + m.col(1) * p[1] + m.col(2) * p[2];
    out_p[0] = pos[0];
    out_p[1] = pos[1];
    out_p[2] = pos[2];
    if (rn == nullptr) continue;
    normals[v] = m.col(0) * rn[0] + m.col(1) * rn[1] + m.col(2) * rn[2];
    rn += 3;
  }
}

// Writes a block's normals divided by their lengths to out_n (count by 3); zero normals stay
// zero. Lanes past `count` (zeros or the previous block's normals) are computed, never written.
// Eigen's 4-wide packet sqrt and division are the exact IEEE operations (std::sqrt would stay
// scalar because of errno).
void NormaliseBlock(const Eigen::Vector4d* normals, int count, double* out_n) {
  alignas(32) double length2[kBlock];
  for (int v = 0; v < kBlock; ++v) {  // written out: Eigen's head<3>() would not vectorise
    const Eigen::Vector4d& n = normals[v];
    length2[v] = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  }
  alignas(32) double inv[kBlock];
  for (int v = 0; v < kBlock; v += 4) {
    Eigen::Map<Eigen::Array4d, Eigen::Aligned32>(inv + v) =
        Eigen::Map<const Eigen::Array4d, Eigen::Aligned32>(length2 + v).sqrt().inverse();
  }
  for (int v = 0; v < kBlock; ++v) inv[v] = length2[v] > 0 ? inv[v] : 0.0;
  for (int v = 0; v < count; ++v) {
    for (int c = 0; c < 3; ++c) out_n[3 * v + c] = normals[v][c] * inv[v];
  }
}

template <int Slots>
void SkinAll(const AffineList& bones, const rig::SkinWeights& weights, const MatX3d& rest_p,
             const MatX3d& rest_n, Eigen::Index first, Eigen::Index last, MatX3d* positions,
             MatX3d* normals) {
  const bool with_normals = rest_n.rows() > 0;
  const Eigen::Index n = std::min(last, rest_p.rows());
  Eigen::Vector4d block_normals[kBlock];
  for (Eigen::Vector4d& normal : block_normals) normal.setZero();
  for (Eigen::Index begin = first; begin < n; begin += kBlock) {
    const int count = static_cast<int>(std::min<Eigen::Index>(kBlock, n - begin));
    const Eigen::Index xyz = 3 * begin;  // first coordinate of the block in #V by 3 arrays
    SkinBlock<Slots>(bones, weights, static_cast<int>(begin), rest_p.data() + xyz,
                     with_normals ? rest_n.data() + xyz : nullptr, count, positions->data() + xyz,
                     block_normals);
    if (with_normals) NormaliseBlock(block_normals, count, normals->data() + xyz);
  }
}

// Skins vertices [first, last) (first a multiple of kBlock).
using SkinFunction = void (*)(const AffineList&, const rig::SkinWeights&, const MatX3d&,
                              const MatX3d&, Eigen::Index, Eigen::Index, MatX3d*, MatX3d*);
// By SkinWeights::uniform_influences: 0 (counts differ) reads each vertex's offsets; 1 to 8 a
// fixed stride (measured in bench/skinning_bench.cpp, docs/PERFORMANCE.md).
constexpr SkinFunction kSkinByUniformCount[9] = {&SkinAll<0>, &SkinAll<1>, &SkinAll<2>,
                                                 &SkinAll<3>, &SkinAll<4>, &SkinAll<5>,
                                                 &SkinAll<6>, &SkinAll<7>, &SkinAll<8>};

}  // namespace

void LinearBlendSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                         const rig::SkinWeights& weights, const AffineList& transforms,
                         MatX3d* positions, MatX3d* normals) {
  const Eigen::Index n = rest_positions.rows();
  const bool with_normals = rest_normals.rows() > 0;
  assert(!with_normals || rest_normals.rows() == n);
  if (weights.empty()) {
    *positions = rest_positions;
    if (with_normals) *normals = rest_normals;
    return;
  }
  assert(weights.vertex_count() == n && "one weight row per vertex");
  positions->resize(n, 3);
  if (with_normals) normals->resize(n, 3);
  if (n == 0) return;
  const int uniform = weights.uniform_influences();
  const SkinFunction skin = kSkinByUniformCount[uniform <= 8 ? uniform : 0];
  if (n <= kParallelSkinningVertices) {
    skin(transforms, weights, rest_positions, rest_normals, 0, n, positions, normals);
    return;
  }
  // Chunks of whole blocks: every vertex's result is the same whichever thread skins it.
  constexpr int kChunk = 64 * kBlock;
  ParallelFor(static_cast<int>(n), kChunk, [&](int begin, int end) {
    skin(transforms, weights, rest_positions, rest_normals, begin, end, positions, normals);
  });
}

}  // namespace marionette::skinning
