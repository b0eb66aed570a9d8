// SkinWeights: per-vertex bone influences, stored as compressed rows: vertex v's influences are
// entries [offset(v), offset(v + 1)) of the flat bone and weight arrays, any number per vertex.
//
// Two sources keep two rules (docs/ARCHITECTURE.md, "Skin weights"):
// - FromDense (seed rigs' DMAT files, the lecture's v' = Σ_i w_i T_i v): every nonzero finite
//   weight exactly as stored, negative ones included, no pruning and no renormalising;
// - FromSparse (glTF, bone heat weights): fixed slots per vertex, each row renormalised to sum 1,
//   as the glTF specification says.
// A vertex without influences (no entries) stays at its rest position under skinning.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/rig/skeleton.h"

namespace marionette::rig {

// Influences per vertex that automatic (bone heat) weights keep, and glTF's two JOINTS sets.
inline constexpr int kMaxInfluences = 8;

// How far a DMAT row's sum may differ from 1 before FromDense warns.
inline constexpr double kWeightSumTolerance = 1e-3;

class SkinWeights {
 public:
  SkinWeights() = default;

  // From a dense #V by #columns weight matrix (a seed DMAT) and the skeleton's weight_column
  // mapping: every nonzero entry of a bone's column, as written (bones without a column
  // contribute nothing). A row whose sum differs from 1 by more than kWeightSumTolerance adds
  // one warning to *warnings (when given) naming `file` and the first such row; it is used as
  // written. Errors (naming `file`): a bone's weight_column outside [0, #columns), a NaN or
  // infinite weight ("row 5, column 2: weight is not a finite number").
  static Result<SkinWeights> FromDense(const Eigen::MatrixXd& dense, const Skeleton& skeleton,
                                       std::string_view file,
                                       std::vector<std::string>* warnings = nullptr);

  // From fixed slots per vertex; `bones` and `weights` are #V by `slots` row-major. Each row is
  // renormalised to sum 1 (a row summing to 0 or less has no influence); slots of weight 0 are
  // dropped. Invalid entries are a programmer mistake (asserted).
  static SkinWeights FromSparse(int vertex_count, int slots, const std::vector<int32_t>& bones,
                                const std::vector<double>& weights);

  bool empty() const { return offsets_.size() <= 1; }
  int vertex_count() const { return empty() ? 0 : static_cast<int>(offsets_.size()) - 1; }
  // Influences of vertex v, and the largest number of any vertex.
  int influence_count(int v) const {
    return static_cast<int>(offsets_[static_cast<size_t>(v) + 1] -
                            offsets_[static_cast<size_t>(v)]);
  }
  int max_influences() const { return max_influences_; }
  // k when every vertex has exactly k ≥ 1 influences (then vertex v's are entries [k·v, k·v + k)),
  // else 0. Skinning takes a fixed-stride path then.
  int uniform_influences() const { return uniform_influences_; }

  // Influences of vertex v: bone indices and their weights, influence_count(v) entries each.
  std::span<const int32_t> bones(int v) const {
    return {bones_.data() + offsets_[static_cast<size_t>(v)],
            static_cast<size_t>(influence_count(v))};
  }
  std::span<const double> weights(int v) const {
    return {weights_.data() + offsets_[static_cast<size_t>(v)],
            static_cast<size_t>(influence_count(v))};
  }
  // The compressed rows: offsets #V + 1 (offsets[0] = 0), bones and weights offsets[#V] each.
  const std::vector<int32_t>& offsets() const { return offsets_; }
  const std::vector<int32_t>& all_bones() const { return bones_; }
  const std::vector<double>& all_weights() const { return weights_; }

  // The bone with the largest weight of vertex v, -1 for a vertex with no positive influence.
  int HeaviestBone(int v) const;

  // The dense #V by C weight matrix (FromDense reads it back exactly): C = 1 + the largest
  // weight_column of `skeleton` (0 when no bone has one), entry (v, bone.weight_column) = the
  // bone's weight at v (bones sharing a column add up); bones without a column are dropped.
  // `skeleton` is the one these weights' bone indices refer to.
  Eigen::MatrixXd ToDense(const Skeleton& skeleton) const;

 private:
  std::vector<int32_t> offsets_;
  std::vector<int32_t> bones_;
  std::vector<double> weights_;
  int max_influences_ = 0;
  int uniform_influences_ = 0;

  void Finish();  // sets max_influences_ and uniform_influences_ from offsets_
};

}  // namespace marionette::rig
