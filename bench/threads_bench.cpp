// Thread scaling of the big work ParallelFor splits (core/base/parallel_for.h), 1 thread against
// 2 in one loop (bench/paired_timing.h; the pool is rebuilt at each switch, about 0.1 ms, against
// calls of 10 ms and more): skinning 1M vertices (the tests' dense rig generator, 4 bones, double
// LBS and float LBS) and evaluating 1000 samples of a clip on a 20 000-vertex rig
// (EvalDocumentOf with vertices), the default character's bone heat weights (one solve per
// bone) and export baking (frames by sample, channels by bone). docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/paired_timing.h"
#include "core/base/parallel_for.h"
#include "core/character/default_character.h"
#include "core/frame/eval_document.h"
#include "core/frame/rig_frame_source.h"
#include "core/gltf/rig_gltf_scene.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/skinning/bone_heat_weights.h"
#include "core/skinning/linear_blend_skinning.h"
#include "core/skinning/linear_blend_skinning_f.h"
#include "core/skinning/packed_skin.h"
#include "tests/support/dense_rig.h"
#include "tests/support/rig_builders.h"

namespace marionette {
namespace {

const character::DefaultCharacter& Character() {
  static const character::DefaultCharacter kCharacter = character::MakeDefaultCharacter().value();
  return kCharacter;
}

const rig::Rig& Million() {
  static const rig::Rig kRig = testing::MakeDenseRig(4, 1000, 1000, 5);  // 10^6 vertices
  return kRig;
}

AffineList Posed(const rig::Rig& rig) {
  return kinematics::PosedTransforms(
      rig.skeleton, std::vector<Vec3>(static_cast<size_t>(rig.skeleton.size()), Vec3(10, 40, 5)));
}

// `work` once on 1 thread (baseline) and once on 2 (fast) per iteration.
template <class Work>
void OneAgainstTwo(benchmark::State& state, std::int64_t items, Work work) {
  bench::RunPaired(
      state, items,
      [&] {
        SetThreadCount(1);
        work();
      },
      [&] {
        SetThreadCount(2);
        work();
      });
}

void BM_ThreadsLinearBlend1M(benchmark::State& state) {
  const rig::Rig& rig = Million();
  const AffineList t = Posed(rig);
  MatX3d p, n;
  OneAgainstTwo(state, rig.mesh.vertices.rows(), [&] {
    skinning::LinearBlendSkinning(rig.mesh.vertices, rig.mesh.normals, rig.weights, t, &p, &n);
    benchmark::DoNotOptimize(p.data());
  });
}

void BM_ThreadsLinearBlendF1M(benchmark::State& state) {
  const rig::Rig& rig = Million();
  const AffineFList t = ToAffineF(Posed(rig));
  const skinning::PackedSkin skin =
      skinning::PackSkin(rig.mesh.vertices, rig.mesh.normals, rig.weights);
  MatX3f p, n;
  OneAgainstTwo(state, rig.mesh.vertices.rows(), [&] {
    skinning::LinearBlendSkinningF(skin, t, &p, &n);
    benchmark::DoNotOptimize(p.data());
  });
}

void BM_ThreadsEval1000Samples(benchmark::State& state) {
  static const rig::Rig kRig = testing::MakeDenseRig(8, 100, 200, 6);  // 20 000 vertices
  animation::Clip clip;
  for (int b = 0; b < kRig.skeleton.size(); ++b) {
    clip.tracks.push_back({.bone = b,
                           .keys = {{.time = 0, .xzx = Vec3(0, 0, 0)},
                                    {.time = 1, .xzx = Vec3(30, 60, -20)},
                                    {.time = 2, .xzx = Vec3(-10, 20, 40)}}});
  }
  const frame::RigFrameSource source(kRig, clip);
  std::vector<double> times;
  for (int i = 0; i < 1000; ++i) times.push_back(i * 0.002);
  OneAgainstTwo(state, 1000, [&] {
    const io::EvalDocument d = frame::EvalDocumentOf(source, {.input = "dense", .times = times});
    benchmark::DoNotOptimize(d.samples.data());
  });
}

BENCHMARK(BM_ThreadsLinearBlend1M)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_ThreadsLinearBlendF1M)->Unit(benchmark::kMillisecond)->Iterations(20);
// Bone heat weights of the default character (21,832 vertices, 32 bones): one solve per bone on
// the threads, after the factorisation (one thread).
void BM_ThreadsBoneHeatWeights(benchmark::State& state) {
  const character::DefaultCharacter& c = Character();
  OneAgainstTwo(state, c.rig.mesh.vertex_count(), [&] {
    benchmark::DoNotOptimize(skinning::BoneHeatWeights(c.rig.mesh, c.rig.skeleton));
  });
}

// Export baking (RigGltfScene's animation): a 200-bone chain keyed on every bone, 2401 frames.
void BM_ThreadsExportBake(benchmark::State& state) {
  static const rig::Rig kRig = testing::MakeChainRig(200, 0.01);
  animation::Clip clip;
  for (int b = 0; b < 200; ++b) {
    clip.tracks.push_back(
        {b, {{0.0, Vec3(b % 7, 0, 0)}, {50.0, Vec3(0, 3.0, -1)}, {100.0, Vec3(5, 0, 1)}}});
  }
  OneAgainstTwo(state, 2401, [&] {
    benchmark::DoNotOptimize(gltf::RigGltfScene(kRig, clip, {24.0, 0, 2400}));
  });
}

BENCHMARK(BM_ThreadsEval1000Samples)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_ThreadsBoneHeatWeights)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_ThreadsExportBake)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace marionette

BENCHMARK_MAIN();
