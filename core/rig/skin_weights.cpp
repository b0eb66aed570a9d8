#include "core/rig/skin_weights.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "core/base/error_location.h"

namespace marionette::rig {
namespace {

// The error for a non-finite entry, or none; `column` is the DMAT column of bone `b`.
std::optional<Error> CheckFinite(double w, std::string_view file, int row, int column) {
  if (std::isfinite(w)) return std::nullopt;
  return MakeError(file, "row " + std::to_string(row) + ", column " + std::to_string(column),
                   "weight is not a finite number");
}

std::string SumWarning(std::string_view file, int row, double sum, int rows_off) {
  return std::string(file) + ": row " + std::to_string(row) + ": weights sum to " +
         std::to_string(sum) + ", not 1 (" + std::to_string(rows_off) +
         " rows differ by more than " + std::to_string(kWeightSumTolerance) + "); used as written";
}

}  // namespace

Result<SkinWeights> SkinWeights::FromDense(const Eigen::MatrixXd& dense, const Skeleton& skeleton,
                                           std::string_view file,
                                           std::vector<std::string>* warnings) {
  const Eigen::Index columns = dense.cols();
  for (int b = 0; b < skeleton.size(); ++b) {
    const int c = skeleton.bone(b).weight_column;
    if (c >= columns) {
      return MakeError(file, "bones[" + std::to_string(skeleton.source_index(b)) + "]",
                       "weight_id " + std::to_string(c) + " but the weight matrix has only " +
                           std::to_string(columns) + " columns");
    }
  }
  SkinWeights result;
  const int vertex_count = static_cast<int>(dense.rows());
  result.offsets_.reserve(static_cast<size_t>(vertex_count) + 1);
  result.offsets_.push_back(0);
  int first_off = -1, rows_off = 0;
  double first_sum = 0;
  for (int v = 0; v < vertex_count; ++v) {
    double sum = 0;
    for (int b = 0; b < skeleton.size(); ++b) {
      const int c = skeleton.bone(b).weight_column;
      if (c < 0) continue;
      const double w = dense(v, c);
      if (std::optional<Error> bad = CheckFinite(w, file, v, c)) return *bad;
      sum += w;
      if (w == 0) continue;
      result.bones_.push_back(b);
      result.weights_.push_back(w);
    }
    result.offsets_.push_back(static_cast<int32_t>(result.bones_.size()));
    if (std::abs(sum - 1.0) > kWeightSumTolerance && result.influence_count(v) > 0) {
      if (rows_off++ == 0) first_off = v, first_sum = sum;
    }
  }
  result.Finish();
  if (rows_off > 0 && warnings != nullptr) {
    warnings->push_back(SumWarning(file, first_off, first_sum, rows_off));
  }
  return result;
}

SkinWeights SkinWeights::FromSparse(int vertex_count, int slots, const std::vector<int32_t>& bones,
                                    const std::vector<double>& weights) {
  assert(slots >= 1);
  assert(bones.size() == static_cast<size_t>(vertex_count) * static_cast<size_t>(slots));
  assert(weights.size() == bones.size());
  SkinWeights result;
  result.offsets_.reserve(static_cast<size_t>(vertex_count) + 1);
  result.offsets_.push_back(0);
  for (int v = 0; v < vertex_count; ++v) {
    const size_t row = static_cast<size_t>(v) * static_cast<size_t>(slots);
    double sum = 0;
    for (int k = 0; k < slots; ++k) sum += weights[row + static_cast<size_t>(k)];
    for (int k = 0; k < slots && sum > 0; ++k) {
      const double w = weights[row + static_cast<size_t>(k)];
      if (w == 0) continue;
      assert(w > 0 && bones[row + static_cast<size_t>(k)] >= 0);
      result.bones_.push_back(bones[row + static_cast<size_t>(k)]);
      result.weights_.push_back(w / sum);
    }
    result.offsets_.push_back(static_cast<int32_t>(result.bones_.size()));
  }
  result.Finish();
  return result;
}

void SkinWeights::Finish() {
  max_influences_ = 0;
  int fewest = vertex_count() > 0 ? influence_count(0) : 0;
  for (int v = 0; v < vertex_count(); ++v) {
    max_influences_ = std::max(max_influences_, influence_count(v));
    fewest = std::min(fewest, influence_count(v));
  }
  uniform_influences_ = fewest == max_influences_ ? max_influences_ : 0;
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
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(vertex_count(), columns);
  for (int v = 0; v < vertex_count(); ++v) {
    for (int k = 0; k < influence_count(v); ++k) {
      const int c = skeleton.bone(bones(v)[static_cast<size_t>(k)]).weight_column;
      if (c >= 0) dense(v, c) += weights(v)[static_cast<size_t>(k)];
    }
  }
  return dense;
}

}  // namespace marionette::rig
