// GPU skinning throughput (shaders/skin.vert) on the machine's OpenGL (Mesa llvmpipe under Xvfb
// here; any GPU elsewhere): the default character (21,832 vertices, at most 8 influences) with
// its influences in the vertex attributes and in the buffer, and the tests' dense rig (100k
// vertices, 18 influences each, buffer only), each by LBS and DQS. Each iteration runs every
// vertex through the vertex shader once (transform feedback into a GPU buffer, rasterisation
// off) and waits for it (glFinish); nothing is read back. Needs a display; without one every
// benchmark reports the error. Results: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/render/gl_program.h"
#include "app/render/hidden_gl_context.h"
#include "app/render/skinned_mesh_gpu.h"
#include "app/ui/default_character_path.h"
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
  GLuint feedback = 0;
  glGenBuffers(1, &feedback);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER,
               static_cast<GLsizeiptr>(gpu.vertex_count()) * 6 * sizeof(float), nullptr,
               GL_DYNAMIC_COPY);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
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

}  // namespace
}  // namespace marionette

int main(int argc, char** argv) {
  using namespace marionette;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Result<std::unique_ptr<render::HiddenGlContext>> context = render::HiddenGlContext::Create();
  if (!context.ok()) {
    std::fprintf(stderr, "gpu_skinning_bench: %s\n", context.error().message.c_str());
    return 1;
  }
  std::printf("renderer: %s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  Result<io::RigFile> character =
      edit::OpenRigFile(app::DefaultCharacterPath(), {.automatic_weights = true});
  if (!character.ok()) {
    std::fprintf(stderr, "gpu_skinning_bench: %s\n", character.error().message.c_str());
    return 1;
  }
  const rig::Rig dense = testing::MakeDenseRig(18, 400, 250, 1);
  using skinning::SkinningMethod;
  for (const SkinningMethod method :
       {SkinningMethod::kLinearBlend, SkinningMethod::kDualQuaternion}) {
    const std::string m(skinning::SkinningMethodName(method));
    benchmark::RegisterBenchmark(("BM_GpuSkinning/character/attributes/" + m).c_str(),
                                 BM_GpuSkinning, Case{&character->rig, method, true})
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_GpuSkinning/character/buffer/" + m).c_str(), BM_GpuSkinning,
                                 Case{&character->rig, method, false})
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_GpuSkinning/dense18/buffer/" + m).c_str(), BM_GpuSkinning,
                                 Case{&dense, method, false})
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
