#include "core/skinning/packed_skin.h"

#include <algorithm>
#include <cassert>

#include "core/base/affine_f.h"

namespace marionette::skinning {
namespace {

// m (#V by 3) by block and coordinate, as PackedSkin::positions.
std::vector<float> ByBlock(const MatX3d& m) {
  const size_t blocks = (static_cast<size_t>(m.rows()) + kSkinBlock - 1) / kSkinBlock;
  std::vector<float> out(blocks * 3 * kSkinBlock, 0.0f);
  for (Eigen::Index v = 0; v < m.rows(); ++v) {
    const size_t block = static_cast<size_t>(v) / kSkinBlock,
                 lane = static_cast<size_t>(v) % kSkinBlock;
    for (int c = 0; c < 3; ++c) {
      out[(3 * block + static_cast<size_t>(c)) * kSkinBlock + lane] = static_cast<float>(m(v, c));
    }
  }
  return out;
}

int InfluencesOf(const rig::SkinWeights& weights, int v) {
  return weights.empty() ? 0 : weights.influence_count(v);
}

// Appends vertex v's slots (its influences, then padding) to s.
void PackVertex(const rig::SkinWeights& weights, int v, int slots, PackedSkin* s) {
  const int count = InfluencesOf(weights, v);
  for (int k = 0; k < slots; ++k) {
    const bool used = k < count;
    s->bones.push_back(used ? weights.bones(v)[static_cast<size_t>(k)] : 0);
    s->weights.push_back(used ? static_cast<float>(weights.weights(v)[static_cast<size_t>(k)]) : 0);
  }
  s->rest_weight.push_back(count == 0 ? 1.0f : 0.0f);
  for (int k = 0; k < count; ++k) {
    s->bone_count = std::max(s->bone_count, weights.bones(v)[static_cast<size_t>(k)] + 1);
  }
}

}  // namespace

PackedSkin PackSkin(const MatX3d& rest_positions, const MatX3d& rest_normals,
                    const rig::SkinWeights& weights) {
  assert(weights.empty() || weights.vertex_count() == rest_positions.rows());
  assert(rest_normals.rows() == 0 || rest_normals.rows() == rest_positions.rows());
  PackedSkin s;
  s.vertex_count = static_cast<int>(rest_positions.rows());
  s.positions = ByBlock(rest_positions);
  s.normals = ByBlock(rest_normals);
  s.first.push_back(0);
  for (int begin = 0; begin < s.vertex_count; begin += kSkinBlock) {
    const int end = std::min(begin + kSkinBlock, s.vertex_count);
    int slots = 1;
    for (int v = begin; v < end; ++v) slots = std::max(slots, InfluencesOf(weights, v));
    for (int v = begin; v < end; ++v) PackVertex(weights, v, slots, &s);
    for (int v = end; v < begin + kSkinBlock; ++v) {  // lanes past the mesh: nothing, weight 0
      s.bones.insert(s.bones.end(), static_cast<size_t>(slots), 0);
      s.weights.insert(s.weights.end(), static_cast<size_t>(slots), 0.0f);
      s.rest_weight.push_back(0.0f);
    }
    s.slots.push_back(slots);
    s.first.push_back(static_cast<int32_t>(s.bones.size()));
  }
  s.offsets.reserve(s.bones.size());
  for (const int32_t bone : s.bones)
    s.offsets.push_back(bone * static_cast<int32_t>(sizeof(AffineF)));
  return s;
}

}  // namespace marionette::skinning
