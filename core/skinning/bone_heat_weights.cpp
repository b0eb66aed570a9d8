#include "core/skinning/bone_heat_weights.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/base/parallel_for.h"

namespace marionette::skinning {
namespace {

constexpr double kMaxCotangent = 1e4;

struct Segment {
  int bone;
  Vec3 a, b;  // rest-space tail and tip
};

std::vector<Segment> WeightedSegments(const rig::Skeleton& s) {
  std::vector<Segment> segments;
  for (int i = 0; i < s.size(); ++i) {
    const rig::Bone& bone = s.bone(i);
    if (bone.weight_column < 0) continue;
    segments.push_back({i, bone.rest_T.translation(), bone.rest_T * Vec3(bone.length, 0, 0)});
  }
  return segments;
}

double DistanceToSegment(const Vec3& p, const Segment& s) {
  const Vec3 ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (s.a + t * ab)).norm();
}

// Cotangent of the angle at `o` in the triangle (o, p, q), clamped to [0, kMaxCotangent].
double ClampedCotangent(const Vec3& o, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - o, v = q - o;
  const double sine = u.cross(v).norm();
  if (sine <= 0) return kMaxCotangent;
  return std::clamp(u.dot(v) / sine, 0.0, kMaxCotangent);
}

// L (positive semi-definite, cotangent weights / 2) and the lumped vertex areas.
void CotangentLaplacian(const rig::Mesh& mesh, Eigen::SparseMatrix<double>* laplacian,
                        Eigen::VectorXd* area) {
  const int n = mesh.vertex_count();
  std::vector<Eigen::Triplet<double>> entries;
  *area = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < mesh.triangle_count(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int o = mesh.triangles(f, k), i = mesh.triangles(f, (k + 1) % 3),
                j = mesh.triangles(f, (k + 2) % 3);
      const double w =
          0.5 * ClampedCotangent(mesh.vertices.row(o), mesh.vertices.row(i), mesh.vertices.row(j));
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
    const Vec3 a = mesh.vertices.row(mesh.triangles(f, 0)),
               b = mesh.vertices.row(mesh.triangles(f, 1)),
               c = mesh.vertices.row(mesh.triangles(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) (*area)[mesh.triangles(f, k)] += third;
  }
  laplacian->resize(n, n);
  laplacian->setFromTriplets(entries.begin(), entries.end());
}

// Sorts (weight, bone) pairs by decreasing weight and keeps at most `slots`. Weights tied with
// the largest one cut (relative 1e-6) are cut with it, so mirror-image bones with equal weight
// (the midline of a symmetric character) are kept or dropped together; at least one is kept.
void PruneInfluences(int slots, std::vector<std::pair<double, int>>* row) {
  std::sort(row->begin(), row->end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  if (static_cast<int>(row->size()) <= slots) return;
  const double cut = (*row)[static_cast<size_t>(slots)].first * (1 + 1e-6);
  size_t keep = 0;
  while (keep < static_cast<size_t>(slots) && (*row)[keep].first > cut) ++keep;
  row->resize(std::max<size_t>(keep, 1));
}

}  // namespace

Result<rig::SkinWeights> BoneHeatWeights(const rig::Mesh& mesh, const rig::Skeleton& skeleton,
                                         int max_influences) {
  const std::vector<Segment> segments = WeightedSegments(skeleton);
  if (segments.empty()) return Error{"bone heat weights: the skeleton has no weighted bone"};
  const int n = mesh.vertex_count();
  Eigen::SparseMatrix<double> laplacian;
  Eigen::VectorXd area;
  CotangentLaplacian(mesh, &laplacian, &area);
  const double floor = 1e-12 * std::max(area.mean(), std::numeric_limits<double>::min());
  // System (L + A H) w = A H p: the paper's (−Δ + H) w = H p multiplied by the areas A (SPD).
  Eigen::SparseMatrix<double> system = laplacian;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(segments.size()));
  std::vector<int> nearest(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v) {
    std::vector<double> distance(segments.size());
    for (size_t s = 0; s < segments.size(); ++s) {
      distance[s] = DistanceToSegment(mesh.vertices.row(v), segments[s]);
    }
    const auto closest = std::min_element(distance.begin(), distance.end());
    const double best = *closest;
    nearest[static_cast<size_t>(v)] = static_cast<int>(closest - distance.begin());
    const double h = std::max(area[v], floor) / std::max(best * best, 1e-24);
    system.coeffRef(v, v) += h;
    // Equidistant bones share the vertex's heat equally (the paper's rule).
    std::vector<size_t> tied;
    for (size_t s = 0; s < segments.size(); ++s) {
      if (distance[s] <= best * (1 + 1e-9) + 1e-300) tied.push_back(s);
    }
    for (size_t s : tied)
      rhs(v, static_cast<Eigen::Index>(s)) = h / static_cast<double>(tied.size());
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success) {
    return Error{"bone heat weights: the diffusion system could not be factorised"};
  }
  // One solve per bone, split over threads: each column is solved as the multi-column solve
  // would (the factor is only read), so the weights do not depend on the thread count.
  Eigen::MatrixXd heat(n, rhs.cols());
  ParallelFor(static_cast<int>(rhs.cols()), 1, [&](int begin, int end) {
    for (int j = begin; j < end; ++j) heat.col(j) = solver.solve(rhs.col(j));
  });
  std::vector<int32_t> bones;
  std::vector<double> weights;
  const int slots = std::min<int>(max_influences, static_cast<int>(segments.size()));
  for (int v = 0; v < n; ++v) {
    std::vector<std::pair<double, int>> row;
    for (size_t s = 0; s < segments.size(); ++s) {
      const double w = std::clamp(heat(v, static_cast<Eigen::Index>(s)), 0.0, 1.0);
      if (std::isfinite(w) && w > 1e-6) row.emplace_back(w, segments[s].bone);
    }
    if (row.empty())
      row.emplace_back(1.0, segments[static_cast<size_t>(nearest[static_cast<size_t>(v)])].bone);
    PruneInfluences(slots, &row);
    for (int k = 0; k < slots; ++k) {
      const bool used = k < static_cast<int>(row.size());
      bones.push_back(used ? row[static_cast<size_t>(k)].second : 0);
      weights.push_back(used ? row[static_cast<size_t>(k)].first : 0.0);
    }
  }
  return rig::SkinWeights::FromSparse(n, slots, std::move(bones), std::move(weights));
}

}  // namespace marionette::skinning
