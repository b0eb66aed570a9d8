// SkinnedMeshGpu's back-face culling: on for a closed rest surface, off for an open one and
// while a bone transform mirrors. Real OpenGL (Mesa llvmpipe under Xvfb); skips without a display.
#include "app/render/skinned_mesh_gpu.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/hidden_gl_test.h"

namespace marionette::render {
namespace {

// The unit corner tetrahedron, wound counter-clockwise seen from outside, on one bone.
rig::Mesh Tetrahedron(int faces) {
  rig::Mesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.normals = mesh.vertices.rowwise().normalized();
  mesh.normals.row(0) << -1, -1, -1;
  MatX3i all(4, 3);
  all << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  mesh.triangles = all.topRows(faces);
  return mesh;
}

rig::SkinWeights OneBone() {
  return rig::SkinWeights::FromSparse(4, 1, {0, 0, 0, 0}, {1, 1, 1, 1});
}

class SkinnedMeshGpuTest : public testing::HiddenGlTest {};

TEST_F(SkinnedMeshGpuTest, ClosedSurfaceCullsBackFacesUnlessABoneMirrors) {
  SkinnedMeshGpu gpu(Tetrahedron(4), OneBone(), 1);
  EXPECT_TRUE(gpu.culls_back_faces());
  Affine mirror = Affine::Identity();
  mirror.linear().diagonal() << -1, 1, 1;
  gpu.SetBoneTransforms({mirror});
  EXPECT_FALSE(gpu.culls_back_faces());
  Affine turned = Affine::Identity();
  turned.linear() = Eigen::AngleAxisd(2.0, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  gpu.SetBoneTransforms({turned});
  EXPECT_TRUE(gpu.culls_back_faces());
}

// The same pose again (the wireframe pass over the shaded mesh) writes nothing; another pose
// writes the buffers (SkinShaderTest.* checks what the GPU skins after each write).
TEST_F(SkinnedMeshGpuTest, TheSamePoseIsUploadedOnce) {
  SkinnedMeshGpu gpu(Tetrahedron(4), OneBone(), 1);
  Affine moved = Affine::Identity();
  moved.translation() << 1, 2, 3;
  gpu.SetBoneTransforms({moved});
  const int uploads = gpu.bone_uploads();  // the constructor uploads the rest pose
  gpu.SetBoneTransforms({moved});
  EXPECT_EQ(gpu.bone_uploads(), uploads);
  moved.translation().x() = 4;
  gpu.SetBoneTransforms({moved});
  EXPECT_EQ(gpu.bone_uploads(), uploads + 1);
}

TEST_F(SkinnedMeshGpuTest, OpenSurfaceDrawsBothSides) {
  SkinnedMeshGpu gpu(Tetrahedron(3), OneBone(), 1);
  EXPECT_FALSE(gpu.culls_back_faces());
}

}  // namespace
}  // namespace marionette::render
