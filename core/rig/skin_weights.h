// SkinWeights: sparse per-vertex bone influences for linear blend skinning.
//
// Every vertex has exactly `influences_per_vertex()` slots (≤ kMaxInfluences); unused slots have
// weight 0 and bone 0. Weights of a vertex are ≥ 0 and sum to 1, or are all 0 for a vertex with
// no influence (such a vertex stays at its rest position under skinning).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/rig/skeleton.h"

namespace marionette::rig {

inline constexpr int kMaxInfluences = 8;

class SkinWeights {
 public:
  SkinWeights() = default;

  // From a dense #V by #columns weight matrix (e.g. a seed DMAT) and the skeleton's
  // weight_column mapping. Keeps the `max_influences` largest positive weights per vertex
  // (ties: lower bone index first) and renormalises them. Errors (naming `file`): a bone's
  // weight_column outside [0, #columns), a NaN or negative weight ("row 5, column 2").
  static Result<SkinWeights> FromDense(const Eigen::MatrixXd& dense, const Skeleton& skeleton,
                                       std::string_view file, int max_influences = kMaxInfluences);

  // From per-vertex lists; `bones` and `weights` are #V by k row-major, k = slots per vertex.
  // Weights are renormalised; invalid entries are a programmer mistake (asserted).
  static SkinWeights FromSparse(int vertex_count, int slots, std::vector<int32_t> bones,
                                std::vector<double> weights);

  bool empty() const { return vertex_count_ == 0; }
  int vertex_count() const { return vertex_count_; }
  int influences_per_vertex() const { return slots_; }

  // Slot arrays of vertex v: `influences_per_vertex()` entries each.
  std::span<const int32_t> bones(int v) const {
    return {bones_.data() + static_cast<size_t>(v) * static_cast<size_t>(slots_),
            static_cast<size_t>(slots_)};
  }
  std::span<const double> weights(int v) const {
    return {weights_.data() + static_cast<size_t>(v) * static_cast<size_t>(slots_),
            static_cast<size_t>(slots_)};
  }
  const std::vector<int32_t>& all_bones() const { return bones_; }     // #V by k row-major
  const std::vector<double>& all_weights() const { return weights_; }  // #V by k row-major

  // The bone with the largest weight of vertex v, -1 for a vertex with no influence.
  int HeaviestBone(int v) const;

  // The dense #V by C weight matrix (FromDense reads it back up to renormalisation): C = 1 + the
  // largest weight_column of `skeleton` (0 when no bone has one), entry (v, bone.weight_column) =
  // the bone's weight at v (bones sharing a column add up); bones without a column are dropped.
  // `skeleton` is the one these weights' bone indices refer to.
  Eigen::MatrixXd ToDense(const Skeleton& skeleton) const;

 private:
  int vertex_count_ = 0;
  int slots_ = 0;
  std::vector<int32_t> bones_;
  std::vector<double> weights_;
};

}  // namespace marionette::rig
