#include "core/rig/skin_weights.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

#include "core/base/error_location.h"

namespace marionette::rig {
namespace {

using Influence = std::pair<int32_t, double>;  // (bone, weight)

// The largest `limit` influences of `all`, by weight descending then bone ascending.
void KeepLargest(std::vector<Influence>* all, int limit) {
  std::sort(all->begin(), all->end(), [](const Influence& a, const Influence& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (static_cast<int>(all->size()) > limit) all->resize(static_cast<size_t>(limit));
}

void NormaliseRow(double* weights, int slots) {
  double sum = 0;
  for (int k = 0; k < slots; ++k) sum += weights[k];
  if (sum <= 0) return;
  for (int k = 0; k < slots; ++k) weights[k] /= sum;
}

}  // namespace

Result<SkinWeights> SkinWeights::FromDense(const Eigen::MatrixXd& dense, const Skeleton& skeleton,
                                           std::string_view file, int max_influences) {
  assert(max_influences >= 1 && max_influences <= kMaxInfluences);
  const Eigen::Index columns = dense.cols();
  for (int b = 0; b < skeleton.size(); ++b) {
    const int c = skeleton.bone(b).weight_column;
    if (c >= columns) {
      return MakeError(file, "bones[" + std::to_string(skeleton.source_index(b)) + "]",
                       "weight_id " + std::to_string(c) + " but the weight matrix has only " +
                           std::to_string(columns) + " columns");
    }
  }
  const int vertex_count = static_cast<int>(dense.rows());
  std::vector<std::vector<Influence>> per_vertex(static_cast<size_t>(vertex_count));
  int slots = 1;
  for (int v = 0; v < vertex_count; ++v) {
    for (int b = 0; b < skeleton.size(); ++b) {
      const int c = skeleton.bone(b).weight_column;
      if (c < 0) continue;
      const double w = dense(v, c);
      if (!std::isfinite(w) || w < 0) {
        return MakeError(file, "row " + std::to_string(v) + ", column " + std::to_string(c),
                         std::isfinite(w) ? "negative weight" : "weight is not a finite number");
      }
      if (w > 0) per_vertex[static_cast<size_t>(v)].emplace_back(b, w);
    }
    KeepLargest(&per_vertex[static_cast<size_t>(v)], max_influences);
    slots = std::max(slots, static_cast<int>(per_vertex[static_cast<size_t>(v)].size()));
  }
  std::vector<int32_t> bones(static_cast<size_t>(vertex_count) * static_cast<size_t>(slots), 0);
  std::vector<double> weights(bones.size(), 0.0);
  for (size_t v = 0; v < per_vertex.size(); ++v) {
    for (size_t k = 0; k < per_vertex[v].size(); ++k) {
      bones[v * static_cast<size_t>(slots) + k] = per_vertex[v][k].first;
      weights[v * static_cast<size_t>(slots) + k] = per_vertex[v][k].second;
    }
  }
  return FromSparse(vertex_count, slots, std::move(bones), std::move(weights));
}

SkinWeights SkinWeights::FromSparse(int vertex_count, int slots, std::vector<int32_t> bones,
                                    std::vector<double> weights) {
  assert(slots >= 1 && slots <= kMaxInfluences);
  assert(bones.size() == static_cast<size_t>(vertex_count) * static_cast<size_t>(slots));
  assert(weights.size() == bones.size());
  SkinWeights result;
  result.vertex_count_ = vertex_count;
  result.slots_ = slots;
  result.bones_ = std::move(bones);
  result.weights_ = std::move(weights);
  for (int v = 0; v < vertex_count; ++v) {
    NormaliseRow(result.weights_.data() + static_cast<size_t>(v) * static_cast<size_t>(slots),
                 slots);
  }
  return result;
}

int SkinWeights::HeaviestBone(int v) const {
  const std::span<const double> w = weights(v);
  const auto it = std::max_element(w.begin(), w.end());
  if (it == w.end() || *it <= 0) return -1;
  return bones(v)[static_cast<size_t>(it - w.begin())];
}

Eigen::MatrixXd SkinWeights::ToDense(const Skeleton& skeleton) const {
  int columns = 0;
  for (const Bone& bone : skeleton.bones()) columns = std::max(columns, bone.weight_column + 1);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(vertex_count_, columns);
  for (int v = 0; v < vertex_count_; ++v) {
    for (int k = 0; k < slots_; ++k) {
      const double w = weights(v)[static_cast<size_t>(k)];
      if (w == 0) continue;  // unused slot
      const int c = skeleton.bone(bones(v)[static_cast<size_t>(k)]).weight_column;
      if (c >= 0) dense(v, c) += w;
    }
  }
  return dense;
}

}  // namespace marionette::rig
