// GPU skinning throughput (shaders/skin.vert) on the machine's OpenGL (Mesa llvmpipe under Xvfb
// here; any GPU elsewhere): the default character (21,832 vertices, at most 8 influences) with
// its influences in the vertex attributes and in the buffer, and the tests' dense rig (100k
// vertices, 18 influences each, buffer only), each by LBS and DQS. Each iteration runs every
// vertex through the vertex shader once (transform feedback into a GPU buffer, rasterisation
// off) and waits for it (glFinish); nothing is read back. "million200" is 1M vertices on 200
// bones with 4 influences each (a game-sized crowd or a film hero mesh); BM_GpuBoneUpload is a
// frame's transfer to the GPU (200 bones' rows and dual quaternions), BM_GpuReadback the skinned
// 1M vertices read back to the CPU (what a tool reading GPU results would pay).
// Needs a display, or `--egl` for a headless EGL context (no X; scripts/gpu_bench.sh); without
// one the program says why. Results: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/render/gl_program.h"
#include "app/render/hidden_gl_context.h"
#include "app/render/skinned_mesh_gpu.h"
#include "app/ui/default_character_path.h"
#include "bench/headless_egl_context.h"
#include "core/edit/open_rig_file.h"
#include "core/kinematics/forward_kinematics.h"
#include "tests/support/dense_rig.h"

namespace marionette {
namespace {

struct Case {
  const rig::Rig* rig;
  skinning::SkinningMethod method;
  bool attributes;  // influences in the vertex attributes where the mesh allows it
};

// A random pose (±45° per channel within the limits) of `skeleton`'s bones, as transforms.
AffineList RandomPose(const rig::Skeleton& skeleton) {
  std::mt19937 rng(5);
  std::vector<Vec3> xzx(static_cast<size_t>(skeleton.size()));
  for (int b = 0; b < skeleton.size(); ++b) {
    for (int c = 0; c < 3; ++c) {
      const double lo = std::max(skeleton.bone(b).xzx_min[c], -45.0);
      const double hi = std::min(skeleton.bone(b).xzx_max[c], 45.0);
      xzx[static_cast<size_t>(b)][c] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  }
  return kinematics::PosedTransforms(skeleton, xzx);
}

// A transform-feedback buffer for `vertices` skinned vertices (position, normal: 6 floats).
GLuint FeedbackBuffer(int vertices) {
  GLuint feedback = 0;
  glGenBuffers(1, &feedback);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(vertices) * 6 * sizeof(float),
               nullptr, GL_DYNAMIC_COPY);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
  return feedback;
}

void BM_GpuSkinning(benchmark::State& state, Case c) {
  Result<render::GlProgram> program =
      render::BuildProgram("skin.vert", "", {"v_position", "v_normal"},
                           render::SkinnedMeshGpu::ProgramDefines(c.method));
  if (!program.ok()) {
    state.SkipWithError(program.error().message.c_str());
    return;
  }
  render::SkinnedMeshGpu gpu(c.rig->mesh, c.rig->weights, c.rig->skeleton.size(), c.attributes);
  gpu.SetBoneTransforms(RandomPose(c.rig->skeleton));
  glUseProgram(program->id());
  gpu.SetUniforms(program->id());
  glUniform1i(program->Uniform("u_heat_bone"), -1);
  const GLuint feedback = FeedbackBuffer(gpu.vertex_count());
  gpu.Bind();
  glEnable(GL_RASTERIZER_DISCARD);
  for (auto _ : state) {
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, gpu.vertex_count());
    glEndTransformFeedback();
    glFinish();
  }
  glDisable(GL_RASTERIZER_DISCARD);
  glDeleteBuffers(1, &feedback);
  state.counters["attribute_path"] = gpu.fixed_influences() ? 1 : 0;
  state.SetItemsProcessed(state.iterations() * gpu.vertex_count());
}

// One frame's upload: every bone's matrix rows and dual quaternion (SkinnedMeshGpu), then
// glFinish. Bytes per frame in the "bytes" counter.
void BM_GpuBoneUpload(benchmark::State& state, const rig::Rig* rig) {
  render::SkinnedMeshGpu gpu(rig->mesh, rig->weights, rig->skeleton.size());
  const AffineList pose = RandomPose(rig->skeleton);
  for (auto _ : state) {
    gpu.SetBoneTransforms(pose);
    glFinish();
  }
  state.counters["bytes"] = static_cast<double>(rig->skeleton.size()) * (12 + 8) * sizeof(float);
}

// The skinned vertices (6 floats each) copied from the GPU to the CPU once per iteration.
void BM_GpuReadback(benchmark::State& state, const rig::Rig* rig) {
  const int n = rig->mesh.vertex_count();
  const GLuint feedback = FeedbackBuffer(n);
  std::vector<float> out(static_cast<size_t>(n) * 6);
  for (auto _ : state) {
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                       static_cast<GLsizeiptr>(out.size() * sizeof(float)), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  glDeleteBuffers(1, &feedback);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(out.size() * sizeof(float)));
}

// Takes `--egl` out of argv; whether it was there.
bool TakeEglFlag(int* argc, char** argv) {
  bool found = false;
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    if (std::strcmp(argv[i], "--egl") == 0) {
      found = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  *argc = kept;
  return found;
}

}  // namespace
}  // namespace marionette

int main(int argc, char** argv) {
  using namespace marionette;
  const bool egl = TakeEglFlag(&argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::unique_ptr<render::HiddenGlContext> window;
  std::unique_ptr<bench::HeadlessEglContext> headless;
  if (egl) {
    Result<std::unique_ptr<bench::HeadlessEglContext>> context =
        bench::HeadlessEglContext::Create();
    if (!context.ok()) {
      std::fprintf(stderr, "gpu_skinning_bench: --egl: %s\n", context.error().message.c_str());
      return 1;
    }
    headless = std::move(context).value();
    std::printf("context: %s\n", headless->source().c_str());
  } else {
    Result<std::unique_ptr<render::HiddenGlContext>> context = render::HiddenGlContext::Create();
    if (!context.ok()) {
      std::fprintf(stderr, "gpu_skinning_bench: %s\n", context.error().message.c_str());
      return 1;
    }
    window = std::move(context).value();
  }
  std::printf("renderer: %s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  // Without the default character (a bare copy of the program) its cases are left out.
  Result<io::RigFile> character =
      edit::OpenRigFile(app::DefaultCharacterPath(), {.automatic_weights = true, .choice = {}});
  if (!character.ok()) {
    std::fprintf(stderr, "gpu_skinning_bench: the default character's cases are left out: %s\n",
                 character.error().message.c_str());
  }
  const rig::Rig dense = testing::MakeDenseRig(18, 400, 250, 1);
  const rig::Rig million = testing::MakeSparseTubeRig(200, 4, 1000, 1000);
  using skinning::SkinningMethod;
  for (const SkinningMethod method :
       {SkinningMethod::kLinearBlend, SkinningMethod::kDualQuaternion}) {
    const std::string m(skinning::SkinningMethodName(method));
    const auto skin = [&](const std::string& name, const rig::Rig* rig, bool attributes) {
      // Wall time: the GPU works while this thread waits in glFinish.
      benchmark::RegisterBenchmark(("BM_GpuSkinning/" + name + "/" + m).c_str(), BM_GpuSkinning,
                                   Case{rig, method, attributes})
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    };
    if (character.ok()) {
      skin("character/attributes", &character->rig, true);
      skin("character/buffer", &character->rig, false);
    }
    skin("dense18/buffer", &dense, false);
    skin("million200/attributes", &million, true);
  }
  benchmark::RegisterBenchmark("BM_GpuBoneUpload/million200", BM_GpuBoneUpload, &million)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_GpuReadback/million200", BM_GpuReadback, &million)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
