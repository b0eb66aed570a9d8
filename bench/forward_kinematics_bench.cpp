// Forward kinematics throughput (DESIGN §2): T_i = T_parent(i) · rest_T_i · R_i · rest_T_i⁻¹ for a
// deterministic random tree of 64 and 1000 bones, one thread. (a) from given local rotations;
// (b) including the twist-bend-twist rotation build R(xzx) per bone (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "bench/paired_timing.h"
#include "core/base/math_types.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/forward_kinematics_f.h"
#include "core/kinematics/pose.h"
#include "core/rig/skeleton.h"
#include "tests/support/float_contract.h"

namespace marionette {
namespace {

// A random tree: bone i's parent is a random earlier bone (bone 0 is the root), so the list is
// already parent-before-child. rest_T rigid with a random rotation and a translation in [-1, 1]³;
// angles (degrees) uniform in [-180, 180).
struct FkData {
  rig::Skeleton skeleton;
  std::vector<Vec3> xzx_degrees;  // #bones
  kinematics::Pose pose;          // R(xzx) per bone
};

FkData MakeData(int bone_count) {
  std::mt19937 rng(7 + static_cast<unsigned>(bone_count));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> degrees(-180.0, 180.0);
  std::vector<rig::Bone> bones(static_cast<size_t>(bone_count));
  for (int i = 0; i < bone_count; ++i) {
    rig::Bone& bone = bones[static_cast<size_t>(i)];
    bone.parent = i == 0 ? -1 : std::uniform_int_distribution<int>(0, i - 1)(rng);
    const Vec3 axis = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
    bone.rest_T.linear() = Eigen::AngleAxisd(3.0 * unit(rng), axis).toRotationMatrix();
    bone.rest_T.translation() = Vec3(unit(rng), unit(rng), unit(rng));
    bone.length = 0.5 + 0.5 * unit(rng);
  }
  FkData data;
  data.skeleton = rig::Skeleton::Create(std::move(bones), "forward_kinematics_bench").value();
  for (int i = 0; i < bone_count; ++i) {
    data.xzx_degrees.emplace_back(degrees(rng), degrees(rng), degrees(rng));
  }
  data.pose = kinematics::PoseFromEulerAngles(data.xzx_degrees);
  return data;
}

// Largest entry difference between ForwardKinematics and the formula written with Eigen's
// Affine products, T_i = T_parent(i) · rest_T_i · R_i · rest_T_i⁻¹.
double MaxDifferenceFromFormula(const FkData& data, const AffineList& transforms) {
  AffineList expected;
  double difference = 0.0;
  for (int i = 0; i < data.skeleton.size(); ++i) {
    const rig::Bone& bone = data.skeleton.bone(i);
    Affine rotation = Affine::Identity();
    rotation.linear() = data.pose.rotations[static_cast<size_t>(i)];
    Affine t = bone.rest_T * rotation * data.skeleton.rest_inverse(i);
    if (bone.parent >= 0) t = expected[static_cast<size_t>(bone.parent)] * t;
    expected.push_back(t);
    const Eigen::Matrix4d error = t.matrix() - transforms[static_cast<size_t>(i)].matrix();
    difference = std::max(difference, error.cwiseAbs().maxCoeff());
  }
  return difference;
}

// (a) Given local rotations (Pose with precomputed Mat3): forward kinematics only.
void BM_ForwardKinematics(benchmark::State& state) {
  const FkData data = MakeData(static_cast<int>(state.range(0)));
  AffineList transforms;
  kinematics::ForwardKinematics(data.skeleton, data.pose, &transforms);
  const double difference = MaxDifferenceFromFormula(data, transforms);
  state.counters["max_diff_vs_formula"] = difference;
  if (!(difference <= 1e-12)) state.SkipWithError("ForwardKinematics differs from the formula");
  for (auto _ : state) {
    kinematics::ForwardKinematics(data.skeleton, data.pose, &transforms);
    benchmark::DoNotOptimize(transforms.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// (b) From twist-bend-twist angles: R(xzx) per bone (PoseFromEulerAngles), then forward kinematics.
void BM_EulerAnglesAndForwardKinematics(benchmark::State& state) {
  const FkData data = MakeData(static_cast<int>(state.range(0)));
  AffineList transforms;
  for (auto _ : state) {
    const kinematics::Pose pose = kinematics::PoseFromEulerAngles(data.xzx_degrees);
    kinematics::ForwardKinematics(data.skeleton, pose, &transforms);
    benchmark::DoNotOptimize(transforms.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// For information: the rotation build alone, EulerAnglesToRotation per bone into a reused Pose.
void BM_EulerAnglesToRotation(benchmark::State& state) {
  const FkData data = MakeData(static_cast<int>(state.range(0)));
  kinematics::Pose pose = data.pose;
  for (auto _ : state) {
    for (size_t i = 0; i < data.xzx_degrees.size(); ++i) {
      pose.rotations[i] = kinematics::EulerAnglesToRotation(data.xzx_degrees[i]);
    }
    benchmark::DoNotOptimize(pose.rotations.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Paired (bench/paired_timing.h): the double FK against the float one in one loop, both from
// given local rotations (the float side's rotation blocks converted once, outside the loop).
// Counter max_rel_err: the float result's error by the contract's measure
// (tests/support/float_contract.h, TransformErrorPerExtent).
void BM_PairedForwardKinematics(benchmark::State& state) {
  const FkData data = MakeData(static_cast<int>(state.range(0)));
  const kinematics::SkeletonF skeleton = kinematics::SkeletonF::From(data.skeleton);
  kinematics::RotationBlocksF rotations;
  AffineFList transforms_f;
  kinematics::RotationsF(data.pose, &rotations);
  AffineList transforms;
  kinematics::ForwardKinematics(data.skeleton, data.pose, &transforms);
  kinematics::ForwardKinematicsF(skeleton, rotations, data.pose.root_translation, &transforms_f);
  AffineList converted;
  for (const AffineF& t : transforms_f) converted.push_back(t.ToAffine());
  const double error = testing::TransformErrorPerExtent(data.skeleton, transforms, converted);
  state.counters["max_rel_err"] = error;
  if (!(error <= 1e-6)) state.SkipWithError("ForwardKinematicsF is outside its contract");
  bench::RunPaired(
      state, state.range(0),
      [&] {
        kinematics::ForwardKinematics(data.skeleton, data.pose, &transforms);
        benchmark::DoNotOptimize(transforms.data());
      },
      [&] {
        kinematics::ForwardKinematicsF(skeleton, rotations, data.pose.root_translation,
                                       &transforms_f);
        benchmark::DoNotOptimize(transforms_f.data());
      });
}

BENCHMARK(BM_ForwardKinematics)->Arg(64)->Arg(1000);
BENCHMARK(BM_PairedForwardKinematics)->Arg(64)->Arg(1000);
BENCHMARK(BM_EulerAnglesAndForwardKinematics)->Arg(64)->Arg(1000);
BENCHMARK(BM_EulerAnglesToRotation)->Arg(64)->Arg(1000);

}  // namespace
}  // namespace marionette

BENCHMARK_MAIN();
