// Automatic skin weights (core/skinning/bone_heat_weights): the seed beast (32k vertices, needs
// ../shared/data) and the default character, against nearest-bone rigid weights in the same run
// (the first step of bone heat: what the diffusion solve adds on top of it).
//
//   ./build/bench/bone_heat_weights_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true   (one command line)
//
// Shared rigs are read from $MARIONETTE_SHARED_DATA, else ../shared/data, ../../shared/data or
// ../../../shared/data (relative to the working folder).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bench/shared_data.h"
#include "core/character/body_mesh.h"
#include "core/character/default_character.h"
#include "core/character/humanoid_skeleton.h"
#include "core/io/seed_rig_reader.h"
#include "core/skinning/bone_heat_weights.h"

namespace {

using namespace marionette;

struct Subject {
  std::string error;  // non-empty: not available, its benchmarks report this
  rig::Mesh mesh;
  rig::Skeleton skeleton;
};

const Subject& Beast() {
  static const Subject beast = [] {
    Subject s;
    const std::optional<std::filesystem::path> data = bench::FindSharedData();
    if (!data) {
      s.error = "shared data (seed-rigs/beast.json) not found";
      return s;
    }
    Result<io::RigFile> loaded = io::ReadSeedRig((*data / "seed-rigs" / "beast.json").string());
    if (!loaded.ok()) {
      s.error = loaded.error().message;
      return s;
    }
    s.mesh = loaded->rig.mesh;
    s.skeleton = loaded->rig.skeleton;
    return s;
  }();
  return beast;
}

const Subject& DefaultCharacter() {
  static const Subject character = [] {
    Subject s;
    s.skeleton = character::HumanoidSkeleton();
    s.mesh = character::BodyMesh(character::BodyShape(s.skeleton), character::kDefaultCellSize);
    return s;
  }();
  return character;
}

// Baseline: each vertex bound rigidly to its nearest weighted bone segment (rest space).
std::vector<int> NearestBoneWeights(const rig::Mesh& mesh, const rig::Skeleton& skeleton) {
  std::vector<int> nearest(static_cast<size_t>(mesh.vertex_count()), -1);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3 p = mesh.vertices.row(v).transpose();
    double best = std::numeric_limits<double>::infinity();
    for (int b = 0; b < skeleton.size(); ++b) {
      const rig::Bone& bone = skeleton.bone(b);
      if (bone.weight_column < 0) continue;
      const Vec3 a = bone.rest_T.translation(), tip = bone.rest_T * Vec3(bone.length, 0, 0);
      const Vec3 ab = tip - a;
      const double t =
          ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d = (p - (a + t * ab)).squaredNorm();
      if (d < best) {
        best = d;
        nearest[static_cast<size_t>(v)] = b;
      }
    }
  }
  return nearest;
}

void RunBoneHeat(benchmark::State& state, const Subject& subject) {
  if (!subject.error.empty()) {
    state.SkipWithError(subject.error.c_str());
    return;
  }
  for (auto _ : state) {
    Result<rig::SkinWeights> weights = skinning::BoneHeatWeights(subject.mesh, subject.skeleton);
    if (!weights.ok()) {
      state.SkipWithError(weights.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(weights->all_weights().data());
  }
  state.counters["vertices"] = subject.mesh.vertex_count();
  state.SetItemsProcessed(state.iterations() * subject.mesh.vertex_count());
}

void RunNearestBone(benchmark::State& state, const Subject& subject) {
  if (!subject.error.empty()) {
    state.SkipWithError(subject.error.c_str());
    return;
  }
  for (auto _ : state) {
    std::vector<int> nearest = NearestBoneWeights(subject.mesh, subject.skeleton);
    benchmark::DoNotOptimize(nearest.data());
  }
  state.SetItemsProcessed(state.iterations() * subject.mesh.vertex_count());
}

void BM_BoneHeatWeights_Beast(benchmark::State& state) { RunBoneHeat(state, Beast()); }
void BM_NearestBone_Beast(benchmark::State& state) { RunNearestBone(state, Beast()); }
void BM_BoneHeatWeights_DefaultCharacter(benchmark::State& state) {
  RunBoneHeat(state, DefaultCharacter());
}
void BM_NearestBone_DefaultCharacter(benchmark::State& state) {
  RunNearestBone(state, DefaultCharacter());
}

// The whole build step of the default character: skeleton, skin mesh, weights, clip.
void BM_MakeDefaultCharacter(benchmark::State& state) {
  for (auto _ : state) {
    Result<character::DefaultCharacter> made = character::MakeDefaultCharacter();
    if (!made.ok()) {
      state.SkipWithError(made.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(made->rig.mesh.vertices.data());
  }
}

BENCHMARK(BM_NearestBone_Beast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoneHeatWeights_Beast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearestBone_DefaultCharacter)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoneHeatWeights_DefaultCharacter)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MakeDefaultCharacter)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
