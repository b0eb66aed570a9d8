// shaders/skin.vert on real OpenGL against the CPU references (core/skinning/skin_mesh.h: LBS
// and DQS): the skinned positions and normals captured by transform feedback, on a generated
// dense rig (20 influences per vertex, some negative), the default character and the seed rigs,
// in several poses. Needs a display (the test script starts Xvfb); skips without.
#include <GLFW/glfw3.h>  // GLFW_INCLUDE_NONE (set by marionette_gui_deps): no <GL/gl.h>
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "app/render/gl_program.h"
#include "app/render/skinned_mesh_gpu.h"
#include "app/ui/default_character_path.h"
#include "core/animation/sample_track.h"
#include "core/edit/open_rig_file.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/pose.h"
#include "core/skinning/skin_mesh.h"
#include "tests/support/dense_rig.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

class SkinShaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (glfwInit() == GLFW_FALSE) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(16, 16, "skin_shader_test", nullptr, nullptr);
    ASSERT_NE(window_, nullptr);
    glfwMakeContextCurrent(window_);
    ASSERT_NE(gladLoadGL(glfwGetProcAddress), 0);
  }
  void TearDown() override {
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  // Largest |GPU − CPU| over positions (divided by the rest mesh's box diagonal) and normals, for
  // each pose (#bones xzx degrees) of `rig`, by both skinning methods, with the influences in
  // the vertex attributes where the mesh allows it and in the buffer.
  void ExpectGpuMatchesCpu(const rig::Rig& rig, const std::vector<std::vector<Vec3>>& poses) {
    for (const bool attributes : {true, false}) {
      for (const skinning::SkinningMethod method :
           {skinning::SkinningMethod::kLinearBlend, skinning::SkinningMethod::kDualQuaternion}) {
        ExpectGpuMatchesCpu(rig, poses, method, attributes);
      }
    }
  }
  void ExpectGpuMatchesCpu(const rig::Rig& rig, const std::vector<std::vector<Vec3>>& poses,
                           skinning::SkinningMethod method, bool attributes) {
    Result<render::GlProgram> program =
        render::BuildProgram("skin.vert", "", {"v_position", "v_normal"},
                             render::SkinnedMeshGpu::ProgramDefines(method));
    ASSERT_TRUE(program.ok()) << program.error().message;
    render::SkinnedMeshGpu gpu(rig.mesh, rig.weights, rig.skeleton.size(), attributes);
    const char* path = gpu.fixed_influences() ? "attributes" : "buffer";
    glUseProgram(program->id());
    gpu.SetUniforms(program->id());
    glUniform1i(program->Uniform("u_heat_bone"), -1);
    const double diagonal =
        (rig.mesh.vertices.colwise().maxCoeff() - rig.mesh.vertices.colwise().minCoeff()).norm();
    for (const std::vector<Vec3>& xzx : poses) {
      AffineList transforms;
      kinematics::ForwardKinematics(rig.skeleton, kinematics::PoseFromEulerAngles(xzx),
                                    &transforms);
      MatX3d cpu_positions, cpu_normals, gpu_positions, gpu_normals;
      skinning::SkinMesh(method, rig.mesh.vertices, rig.mesh.normals, rig.weights, transforms,
                         &cpu_positions, &cpu_normals);
      gpu.SetBoneTransforms(transforms);
      gpu.Capture(&gpu_positions, &gpu_normals);
      ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
      const double position_error = (gpu_positions - cpu_positions).cwiseAbs().maxCoeff();
      const double normal_error = (gpu_normals - cpu_normals).cwiseAbs().maxCoeff();
      std::printf("%s %s %s: max position error %.3g (%.3g x diagonal), normal error %.3g\n",
                  rig.name.c_str(), std::string(skinning::SkinningMethodName(method)).c_str(), path,
                  position_error, position_error / diagonal, normal_error);
      EXPECT_LE(position_error, 1e-5 * diagonal) << rig.name;
      EXPECT_LE(normal_error, 1e-5) << rig.name;  // measured at most 3.6e-7 (llvmpipe)
    }
  }

  GLFWwindow* window_ = nullptr;
};

// The rest pose, `count` random poses inside the limits, and the clip at a few times.
std::vector<std::vector<Vec3>> Poses(const io::RigFile& input, int count) {
  const rig::Skeleton& skeleton = input.rig.skeleton;
  std::vector<std::vector<Vec3>> poses = {std::vector<Vec3>(skeleton.size(), Vec3::Zero())};
  std::mt19937 rng(11);
  for (int p = 0; p < count; ++p) {
    std::vector<Vec3> xzx(static_cast<size_t>(skeleton.size()));
    for (int b = 0; b < skeleton.size(); ++b) {
      for (int c = 0; c < 3; ++c) {
        std::uniform_real_distribution<double> angle(skeleton.bone(b).xzx_min[c],
                                                     skeleton.bone(b).xzx_max[c]);
        xzx[static_cast<size_t>(b)][c] = angle(rng);
      }
    }
    poses.push_back(xzx);
  }
  for (double t : {0.5, 1.4, 2.5}) {
    std::vector<Vec3> xzx;
    animation::SampleClip(input.clip, t, skeleton.size(), &xzx);
    poses.push_back(xzx);
  }
  return poses;
}

// 20 bones, every one on every vertex, weights down to about −1e-4: the rest pose and 4 random
// poses (±60° per channel).
TEST_F(SkinShaderTest, DenseNegativeWeightsMatchTheCpuReference) {
  const rig::Rig rig = testing::MakeDenseRig(20, 41, 24, 7);
  ASSERT_GE(rig.weights.max_influences(), 18);
  std::vector<std::vector<Vec3>> poses = {std::vector<Vec3>(20, Vec3::Zero())};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-60, 60);
  for (int p = 0; p < 4; ++p) {
    std::vector<Vec3> xzx(20);
    for (Vec3& a : xzx) a = Vec3(angle(rng), angle(rng), angle(rng));
    poses.push_back(xzx);
  }
  ExpectGpuMatchesCpu(rig, poses);
}

TEST_F(SkinShaderTest, DefaultCharacterMatchesTheCpuReference) {
  Result<io::RigFile> input =
      edit::OpenRigFile(app::DefaultCharacterPath(), {.automatic_weights = true, .choice = {}});
  ASSERT_TRUE(input.ok()) << input.error().message;
  ExpectGpuMatchesCpu(input->rig, Poses(*input, 4));
}

TEST_F(SkinShaderTest, SeedRigsMatchTheCpuReference) {
  for (const char* name : {"robot-arm", "ikea-lamp", "beast"}) {
    const std::string file = std::string("seed-rigs/") + name + ".json";
    MARIONETTE_REQUIRE_SHARED_DATA(file);
    Result<io::RigFile> input =
        edit::OpenRigFile(testing::SharedDataPath(file), {.automatic_weights = true, .choice = {}});
    ASSERT_TRUE(input.ok()) << input.error().message;
    ExpectGpuMatchesCpu(input->rig, Poses(*input, 3));
  }
}

TEST_F(SkinShaderTest, ABrokenShaderNameIsAClearError) {
  Result<render::GlProgram> program = render::BuildProgram("missing.vert", "");
  ASSERT_FALSE(program.ok());
  EXPECT_EQ(program.error().message, "missing.vert: no such embedded shader");
}

}  // namespace
}  // namespace marionette
