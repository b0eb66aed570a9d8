// CPU skinning throughput, positions + normals, one thread (MARIONETTE_THREADS=1 for the plain
// benchmarks; the paired ones set it), on two meshes: "sparse4" (100k
// vertices, 4 influences per vertex, 64 bones) and "dense18" (the tests' generated dense rig,
// 100k vertices, 18 bones each with a weight on every vertex, some slightly negative). Compares
// marionette::skinning::LinearBlendSkinning with a naive per-influence Eigen baseline, and
// DualQuaternionSkinning with LBS, in the same run (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "bench/paired_timing.h"
#include "core/base/math_types.h"
#include "core/base/parallel_for.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/rig/skin_weights.h"
#include "core/skinning/dual_quaternion_skinning.h"
#include "core/skinning/dual_quaternion_skinning_f.h"
#include "core/skinning/linear_blend_skinning.h"
#include "core/skinning/linear_blend_skinning_f.h"
#include "core/skinning/packed_skin.h"
#include "core/skinning/rigid_skinning.h"
#include "tests/support/dense_rig.h"
#include "tests/support/float_contract.h"

namespace marionette {
namespace {

constexpr int kVertices = 100'000;
constexpr int kInfluences = 4;
constexpr int kBones = 64;
constexpr int kDenseBones = 18;                             // influences per vertex of dense18
constexpr int kDenseRings = 400, kDenseRingVertices = 250;  // 100k vertices

// Deterministic synthetic character: rest positions in [-1, 1]³ (rest space), unit normals,
// 4 distinct bones per vertex with positive weights summing to 1, rigid bone transforms.
struct SkinningData {
  MatX3d rest_positions;  // #V by 3
  MatX3d rest_normals;    // #V by 3, unit
  rig::SkinWeights weights;
  AffineList transforms;  // #bones, rest -> posed space
};

Vec3 RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  return Vec3(normal(rng), normal(rng), normal(rng)).normalized();
}

SkinningData MakeData() {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> positive(0.05, 1.0);
  std::uniform_int_distribution<int32_t> bone(0, kBones - 1);
  SkinningData data;
  data.rest_positions.resize(kVertices, 3);
  data.rest_normals.resize(kVertices, 3);
  std::vector<int32_t> bones(static_cast<size_t>(kVertices) * kInfluences);
  std::vector<double> weights(bones.size());
  for (int v = 0; v < kVertices; ++v) {
    data.rest_positions.row(v) = Vec3(unit(rng), unit(rng), unit(rng)).transpose();
    data.rest_normals.row(v) = RandomUnit(rng).transpose();
    for (int k = 0; k < kInfluences; ++k) {
      const size_t slot = static_cast<size_t>(v) * kInfluences + static_cast<size_t>(k);
      bool repeated = true;
      while (repeated) {  // distinct bones within a vertex
        bones[slot] = bone(rng);
        repeated = false;
        for (int j = 0; j < k; ++j)
          repeated |= bones[slot - static_cast<size_t>(j + 1)] == bones[slot];
      }
      weights[slot] = positive(rng);
    }
  }
  data.weights = rig::SkinWeights::FromSparse(kVertices, kInfluences, std::move(bones),
                                              std::move(weights));  // renormalises to sum 1
  for (int b = 0; b < kBones; ++b) {
    Affine t = Affine::Identity();
    const Vec3 axis = RandomUnit(rng);
    t.linear() = Eigen::AngleAxisd(3.0 * unit(rng), axis).toRotationMatrix();
    t.translation() = Vec3(unit(rng), unit(rng), unit(rng));
    data.transforms.push_back(t);
  }
  return data;
}

// The generated dense rig in a random pose (±60° per channel), transforms from FK.
SkinningData MakeDenseData() {
  const rig::Rig rig = testing::MakeDenseRig(kDenseBones, kDenseRings, kDenseRingVertices, 1);
  SkinningData data;
  data.rest_positions = rig.mesh.vertices;
  data.rest_normals = rig.mesh.normals;
  data.weights = rig.weights;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-60.0, 60.0);
  std::vector<Vec3> xzx(kDenseBones);
  for (Vec3& a : xzx) a = Vec3(angle(rng), angle(rng), angle(rng));
  data.transforms = kinematics::PosedTransforms(rig.skeleton, xzx);
  return data;
}

const SkinningData& Sparse() {
  static const SkinningData kData = MakeData();
  return kData;
}

const SkinningData& Dense() {
  static const SkinningData kData = MakeDenseData();
  return kData;
}

using DataFunction = const SkinningData& (*)();

// The baseline: Σ_i w_i (T_i v) and Σ_i w_i (T_i.linear() n) per vertex with Eigen's Affine3d ×
// Vector3d, then the normal renormalised.
void NaiveSkinning(const SkinningData& data, MatX3d* positions, MatX3d* normals) {
  const int n = static_cast<int>(data.rest_positions.rows());
  positions->resize(n, 3);
  normals->resize(n, 3);
  for (int v = 0; v < n; ++v) {
    const Vec3 rest_p = data.rest_positions.row(v).transpose();
    const Vec3 rest_n = data.rest_normals.row(v).transpose();
    Vec3 p = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
    const auto bones = data.weights.bones(v);
    const auto weights = data.weights.weights(v);
    for (size_t k = 0; k < bones.size(); ++k) {
      const Affine& t = data.transforms[static_cast<size_t>(bones[k])];
      p += weights[k] * (t * rest_p);
      normal += weights[k] * (t.linear() * rest_n);
    }
    positions->row(v) = p.transpose();
    normals->row(v) = normal.normalized().transpose();
  }
}

void BM_NaiveSkinning(benchmark::State& state, DataFunction make) {
  const SkinningData& data = make();
  MatX3d positions, normals;
  for (auto _ : state) {
    NaiveSkinning(data, &positions, &normals);
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * data.rest_positions.rows());
}

// Largest coordinate difference between two #V by 3 results.
double MaxDifference(const MatX3d& a, const MatX3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

void BM_LinearBlendSkinning(benchmark::State& state, DataFunction make) {
  const SkinningData& data = make();
  MatX3d positions, normals, naive_positions, naive_normals;
  skinning::LinearBlendSkinning(data.rest_positions, data.rest_normals, data.weights,
                                data.transforms, &positions, &normals);
  NaiveSkinning(data, &naive_positions, &naive_normals);
  const double error =
      std::max(MaxDifference(positions, naive_positions), MaxDifference(normals, naive_normals));
  state.counters["max_diff_vs_naive"] = error;
  if (!(error <= 1e-12)) state.SkipWithError("LinearBlendSkinning differs from the naive sum");
  for (auto _ : state) {
    skinning::LinearBlendSkinning(data.rest_positions, data.rest_normals, data.weights,
                                  data.transforms, &positions, &normals);
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * data.rest_positions.rows());
}

// For information: each vertex follows only its heaviest bone.
void BM_RigidSkinning(benchmark::State& state, DataFunction make) {
  const SkinningData& data = make();
  MatX3d positions, normals;
  for (auto _ : state) {
    skinning::RigidSkinning(data.rest_positions, data.rest_normals, data.weights, data.transforms,
                            &positions, &normals);
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * data.rest_positions.rows());
}

// Kavan's dual-quaternion skinning; counters: vertices that fell back to LBS (none: every bone
// is rigid).
void BM_DualQuaternionSkinning(benchmark::State& state, DataFunction make) {
  const SkinningData& data = make();
  MatX3d positions, normals;
  int fallbacks = 0;
  for (auto _ : state) {
    fallbacks =
        skinning::DualQuaternionSkinning(data.rest_positions, data.rest_normals, data.weights,
                                         data.transforms, &positions, &normals);
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
    benchmark::ClobberMemory();
  }
  state.counters["lbs_fallbacks"] = fallbacks;
  state.SetItemsProcessed(state.iterations() * data.rest_positions.rows());
}

// Records the float result's errors against the double one as counters (pos_err_per_extent,
// normal_err; tests/support/float_contract.h) and reports an error when they are outside the
// contract (1e-6): a speed of wrong results is not measured.
bool WithinContract(benchmark::State& state, const SkinningData& data, const MatX3d& reference,
                    const MatX3f& positions, double normal_error) {
  const double position_error =
      testing::PositionErrorPerExtent(data.rest_positions, reference, positions);
  state.counters["pos_err_per_extent"] = position_error;
  state.counters["normal_err"] = normal_error;
  if (position_error <= 1e-6 && normal_error <= 1e-6) return true;
  state.SkipWithError("the float kernel is outside its precision contract");
  return false;
}

// Paired: the double kernel against the float one in one loop (bench/paired_timing.h). The
// float inputs (PackedSkin, AffineF) are prepared once outside the loop, as the viewport keeps
// them; the transforms' conversion is included (the float FK will produce them directly).
void BM_PairedLinearBlend(benchmark::State& state, DataFunction make, bool with_normals) {
  SetThreadCount(1);  // the kernels themselves: one thread (threads_bench measures two)
  const SkinningData& data = make();
  const MatX3d no_normals(0, 3);
  const MatX3d& rest_normals = with_normals ? data.rest_normals : no_normals;
  const skinning::PackedSkin skin =
      skinning::PackSkin(data.rest_positions, rest_normals, data.weights);
  AffineFList transforms;
  MatX3d positions, normals;
  MatX3f positions_f, normals_f;
  ToAffineF(data.transforms, &transforms);
  skinning::LinearBlendSkinning(data.rest_positions, rest_normals, data.weights, data.transforms,
                                &positions, &normals);
  skinning::LinearBlendSkinningF(skin, transforms, &positions_f, &normals_f);
  if (!WithinContract(state, data, positions, positions_f,
                      testing::ScaledNormalError(rest_normals, data.weights, data.transforms,
                                                 normals, normals_f))) {
    return;
  }
  bench::RunPaired(
      state, data.rest_positions.rows(),
      [&] {
        skinning::LinearBlendSkinning(data.rest_positions, rest_normals, data.weights,
                                      data.transforms, &positions, &normals);
        benchmark::DoNotOptimize(positions.data());
      },
      [&] {
        ToAffineF(data.transforms, &transforms);
        skinning::LinearBlendSkinningF(skin, transforms, &positions_f, &normals_f);
        benchmark::DoNotOptimize(positions_f.data());
      });
}

void BM_PairedDualQuaternion(benchmark::State& state, DataFunction make) {
  SetThreadCount(1);
  const SkinningData& data = make();
  const skinning::PackedSkin skin =
      skinning::PackSkin(data.rest_positions, data.rest_normals, data.weights);
  AffineFList transforms;
  MatX3d positions, normals;
  MatX3f positions_f, normals_f;
  ToAffineF(data.transforms, &transforms);
  skinning::DualQuaternionSkinning(data.rest_positions, data.rest_normals, data.weights,
                                   data.transforms, &positions, &normals);
  skinning::DualQuaternionSkinningF(skin, transforms, &positions_f, &normals_f);
  // DQS normals are rotated, never shortened: no scaling (empty weights).
  if (!WithinContract(state, data, positions, positions_f,
                      testing::ScaledNormalError(data.rest_normals, rig::SkinWeights{},
                                                 data.transforms, normals, normals_f))) {
    return;
  }
  bench::RunPaired(
      state, data.rest_positions.rows(),
      [&] {
        skinning::DualQuaternionSkinning(data.rest_positions, data.rest_normals, data.weights,
                                         data.transforms, &positions, &normals);
        benchmark::DoNotOptimize(positions.data());
      },
      [&] {
        ToAffineF(data.transforms, &transforms);
        skinning::DualQuaternionSkinningF(skin, transforms, &positions_f, &normals_f);
        benchmark::DoNotOptimize(positions_f.data());
      });
}

BENCHMARK_CAPTURE(BM_PairedLinearBlend, sparse4, &Sparse, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PairedLinearBlend, sparse4_positions, &Sparse, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PairedLinearBlend, dense18, &Dense, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PairedDualQuaternion, sparse4, &Sparse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PairedDualQuaternion, dense18, &Dense)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NaiveSkinning, sparse4, &Sparse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LinearBlendSkinning, sparse4, &Sparse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DualQuaternionSkinning, sparse4, &Sparse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RigidSkinning, sparse4, &Sparse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NaiveSkinning, dense18, &Dense)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LinearBlendSkinning, dense18, &Dense)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DualQuaternionSkinning, dense18, &Dense)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace marionette

BENCHMARK_MAIN();
