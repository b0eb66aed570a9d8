#include "app/render/scene_frame_bytes.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace marionette::render {
namespace {

// A frame with one of everything, so a change of any field of any part can be seen.
SceneFrame Full() {
  SceneFrame f;
  f.transforms.assign(2, Affine::Identity());
  f.ghosts.push_back({AffineList(2, Affine::Identity())});
  f.bones.push_back({Affine::Identity(), 0.3});
  f.handles.push_back({Vec3(0.1, 0.2, 0.3)});
  f.trail = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  f.gizmo.push_back({{Vec3(0, 1, 0), Vec3(0, 2, 0)}});
  return f;
}

std::string Bytes(const SceneFrame& f) {
  std::string bytes;
  AppendSceneFrameBytes(f, &bytes);
  return bytes;
}

// The same frame gives the same bytes; every field, changed alone, changes them (a field left out
// of AppendSceneFrameBytes would let the editor skip a frame that draws something new).
TEST(SceneFrameBytes, EveryFieldChangesTheBytes) {
  const std::string base = Bytes(Full());
  EXPECT_EQ(Bytes(Full()), base);
  const std::vector<std::function<void(SceneFrame&)>> changes = {
      [](SceneFrame& f) { f.camera.view(0, 3) = 1; },
      [](SceneFrame& f) { f.camera.projection(1, 1) = 2; },
      [](SceneFrame& f) { f.camera.eye.z() = 5; },
      [](SceneFrame& f) { f.x = 1; },
      [](SceneFrame& f) { f.y = 1; },
      [](SceneFrame& f) { f.width = 10; },
      [](SceneFrame& f) { f.height = 10; },
      [](SceneFrame& f) { f.transforms[1].translation().x() = 0.5; },
      [](SceneFrame& f) { f.transforms.pop_back(); },
      [](SceneFrame& f) { f.grid = false; },
      [](SceneFrame& f) { f.grid_image = true; },
      [](SceneFrame& f) { f.mesh = false; },
      [](SceneFrame& f) { f.wireframe = true; },
      [](SceneFrame& f) { f.heat_bone = 1; },
      [](SceneFrame& f) { f.skinning = skinning::SkinningMethod::kDualQuaternion; },
      [](SceneFrame& f) { f.mesh_color[0] = 0; },
      [](SceneFrame& f) { f.ghosts[0].transforms[0].translation().y() = 1; },
      [](SceneFrame& f) { f.ghosts[0].color[3] = 1; },
      [](SceneFrame& f) { f.ghosts.clear(); },
      [](SceneFrame& f) { f.bones[0].frame.translation().z() = 1; },
      [](SceneFrame& f) { f.bones[0].length = 0.4; },
      [](SceneFrame& f) { f.bones[0].color[1] = 0; },
      [](SceneFrame& f) { f.handles[0].position.x() = 0; },
      [](SceneFrame& f) { f.handles[0].size = 0.05; },
      [](SceneFrame& f) { f.handles[0].color[2] = 1; },
      [](SceneFrame& f) { f.trail[1].y() = 1; },
      [](SceneFrame& f) { f.trail.pop_back(); },
      [](SceneFrame& f) { f.gizmo[0].points[0].x() = 1; },
      [](SceneFrame& f) { f.gizmo[0].closed = true; },
      [](SceneFrame& f) { f.gizmo[0].width = 0.01; },
      [](SceneFrame& f) { f.gizmo[0].color[0] = 0; },
      [](SceneFrame& f) { f.trail_color[0] = 0; },
      [](SceneFrame& f) { f.background[2] = 0; },
  };
  for (size_t i = 0; i < changes.size(); ++i) {
    SceneFrame f = Full();
    changes[i](f);
    EXPECT_NE(Bytes(f), base) << "change " << i;
  }
}

// Two trails split differently are not confused: lengths are part of the bytes.
TEST(SceneFrameBytes, LengthsSeparateTheLists) {
  SceneFrame a, b;
  a.trail = {Vec3(1, 2, 3)};
  b.gizmo.push_back({{Vec3(1, 2, 3)}});
  EXPECT_NE(Bytes(a), Bytes(b));
}

}  // namespace
}  // namespace marionette::render
