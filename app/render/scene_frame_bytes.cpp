#include "app/render/scene_frame_bytes.h"

#include <type_traits>
#include <vector>

namespace marionette::render {
namespace {

// A field that is not listed below draws without being compared: a frame that changes only it
// would be skipped. These mirrors hold the fields AppendSceneFrameBytes writes, in order; a
// field added to SceneFrame or a part of it changes that struct's size, and the build stops here
// until the field is written and mirrored. (Sizes differ between targets, as Eigen's alignment
// does; the mirrors follow them.)
struct CameraFields {
  Eigen::Matrix4d view, projection;
  Vec3 eye;
};
struct BoneFields {
  Affine frame;
  double length;
  Color color;
};
struct PointFields {
  Vec3 position;
  double size;
  Color color;
};
struct StripFields {
  std::vector<Vec3> points;
  bool closed;
  double width;
  Color color;
};
struct GhostFields {
  AffineList transforms;
  Color color;
};
struct FrameFields {
  SceneCamera camera;
  int x, y, width, height;
  AffineList transforms;
  bool grid, grid_image, mesh, wireframe;
  int heat_bone;
  bool textured;
  skinning::SkinningMethod skinning;
  Color mesh_color;
  std::vector<Ghost> ghosts;
  std::vector<BoneDrawing> bones;
  std::vector<PointDrawing> handles;
  std::vector<Vec3> trail;
  std::vector<StripDrawing> gizmo;
  Color trail_color, background;
};
static_assert(sizeof(SceneFrame) == sizeof(FrameFields) &&
                  sizeof(SceneCamera) == sizeof(CameraFields) &&
                  sizeof(BoneDrawing) == sizeof(BoneFields) &&
                  sizeof(PointDrawing) == sizeof(PointFields) &&
                  sizeof(StripDrawing) == sizeof(StripFields) &&
                  sizeof(Ghost) == sizeof(GhostFields),
              "a field of SceneFrame or of a part of it is not in AppendSceneFrameBytes");

template <typename T>
void Put(const T& value, std::string* bytes) {
  static_assert(std::is_trivially_copyable_v<T>);
  bytes->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename Derived>
void PutMatrix(const Eigen::DenseBase<Derived>& m, std::string* bytes) {
  for (Eigen::Index i = 0; i < m.size(); ++i) Put(m.derived().data()[i], bytes);
}

void PutTransforms(const AffineList& transforms, std::string* bytes) {
  Put(transforms.size(), bytes);
  for (const Affine& t : transforms) PutMatrix(t.matrix(), bytes);
}

void PutStrip(const StripDrawing& strip, std::string* bytes) {
  Put(strip.points.size(), bytes);
  for (const Vec3& p : strip.points) PutMatrix(p, bytes);
  Put(strip.closed, bytes);
  Put(strip.width, bytes);
  PutMatrix(strip.color, bytes);
}

}  // namespace

void AppendSceneFrameBytes(const SceneFrame& frame, std::string* bytes) {
  PutMatrix(frame.camera.view, bytes);
  PutMatrix(frame.camera.projection, bytes);
  PutMatrix(frame.camera.eye, bytes);
  for (const int v : {frame.x, frame.y, frame.width, frame.height, frame.heat_bone}) Put(v, bytes);
  PutTransforms(frame.transforms, bytes);
  for (const bool b : {frame.grid, frame.grid_image, frame.mesh, frame.wireframe, frame.textured}) {
    Put(b, bytes);
  }
  Put(frame.skinning, bytes);
  PutMatrix(frame.mesh_color, bytes);
  Put(frame.ghosts.size(), bytes);
  for (const Ghost& ghost : frame.ghosts) {
    PutTransforms(ghost.transforms, bytes);
    PutMatrix(ghost.color, bytes);
  }
  Put(frame.bones.size(), bytes);
  for (const BoneDrawing& bone : frame.bones) {
    PutMatrix(bone.frame.matrix(), bytes);
    Put(bone.length, bytes);
    PutMatrix(bone.color, bytes);
  }
  Put(frame.handles.size(), bytes);
  for (const PointDrawing& handle : frame.handles) {
    PutMatrix(handle.position, bytes);
    Put(handle.size, bytes);
    PutMatrix(handle.color, bytes);
  }
  Put(frame.trail.size(), bytes);
  for (const Vec3& p : frame.trail) PutMatrix(p, bytes);
  Put(frame.gizmo.size(), bytes);
  for (const StripDrawing& strip : frame.gizmo) PutStrip(strip, bytes);
  PutMatrix(frame.trail_color, bytes);
  PutMatrix(frame.background, bytes);
}

}  // namespace marionette::render
